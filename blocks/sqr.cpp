// SQR: square root, 0 for a negative input.
#include <cmath>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { X, Y };

void step(BlockIo& io) {
  const float x = io.real(X);
  io.set_real(Y, x > 0.0f ? std::sqrt(x) : 0.0f);
}

const BlockRegistration reg{stateless<step>({
    .name = "SQR",
    .family = "arithmetic",
    .summary = "Square root: Y = √X",
    .algorithm = "Y = √X in REAL (float32, correctly rounded). X < 0 gives the substitute value Y = 0 (DCC rule: "
                 "no result is NaN).",
    .pins = {in("X", DataType::REAL, 0, "", "radicand"), out("Y", DataType::REAL, "", "square root")},
})};

}  // namespace
}  // namespace fbc::blocks
