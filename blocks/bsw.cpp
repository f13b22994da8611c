// BSW: binary changeover switch.
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { I0, I1, I, Q };

void step(BlockIo& io) { io.set_bool(Q, io.boolean(io.boolean(I) ? I1 : I0)); }

const BlockRegistration reg{stateless<step>({
    .name = "BSW",
    .family = "switching",
    .summary = "Binary switch: Q = I0 or I1 by I",
    .algorithm = "Q = I0 while I = 0, Q = I1 while I = 1.",
    .pins = {in("I0", DataType::BOOL, 0, "", "output while I = 0"),
             in("I1", DataType::BOOL, 0, "", "output while I = 1"), in("I", DataType::BOOL, 0, "", "switch setting"),
             out("Q", DataType::BOOL, "", "selected input")},
})};

}  // namespace
}  // namespace fbc::blocks
