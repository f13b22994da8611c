// TEST_REQ: a test-only block with a required input, for the "left open" error.
#include "engine/block_type.hpp"

namespace fbc::testing {
namespace {

void required_step(BlockIo& io) { io.set_real(1, io.real(0)); }

const BlockRegistration required_registration{stateless<required_step>({
    .name = "TEST_REQ",
    .family = "test",
    .summary = "test-only: Y = U, U required",
    .algorithm = "Y = U",
    .pins = {in("U", DataType::REAL, 0, "", "required input").need(), out("Y", DataType::REAL, "", "output")},
    .dcc_standard = false,
})};

}  // namespace
}  // namespace fbc::testing
