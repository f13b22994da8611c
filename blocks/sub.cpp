// SUB: difference of two REAL inputs.
#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { X1, X2, Y };

void step(BlockIo& io) { io.set_real(Y, finite(io.real(X1) - io.real(X2))); }

const BlockRegistration reg{stateless<step>({
    .name = "SUB",
    .family = "arithmetic",
    .summary = "Subtractor: Y = X1 - X2",
    .algorithm = "Y = X1 - X2 in REAL (float32); overflow saturates at ±3.40282e38.",
    .pins = {in("X1", DataType::REAL, 0, "", "minuend"), in("X2", DataType::REAL, 0, "", "subtrahend"),
             out("Y", DataType::REAL, "", "difference")},
})};

}  // namespace
}  // namespace fbc::blocks
