// MUL: product of four REAL inputs.
#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { X1, X2, X3, X4, Y };

void step(BlockIo& io) { io.set_real(Y, finite(io.real(X1) * io.real(X2) * io.real(X3) * io.real(X4))); }

const BlockRegistration reg{stateless<step>({
    .name = "MUL",
    .family = "arithmetic",
    .summary = "Multiplier: Y = X1 · X2 · X3 · X4",
    .algorithm = "Y = X1 · X2 · X3 · X4 in REAL (float32), left to right; unused inputs default to 1; "
                 "overflow saturates at ±3.40282e38.",
    .pins = {in("X1", DataType::REAL, 1, "", "factor 1"), in("X2", DataType::REAL, 1, "", "factor 2"),
             in("X3", DataType::REAL, 1, "", "factor 3"), in("X4", DataType::REAL, 1, "", "factor 4"),
             out("Y", DataType::REAL, "", "product")},
})};

}  // namespace
}  // namespace fbc::blocks
