// LN: natural logarithm.
#include <cmath>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { X, Y, QF };

void step(BlockIo& io) {
  const float x = io.real(X);
  const bool bad = !(x > 0.0f);
  io.set_real(Y, bad ? -std::numeric_limits<float>::max() : std::log(x));
  io.set_bool(QF, bad);
}

const BlockRegistration reg{stateless<step>({
    .name = "LN",
    .family = "trigonometric",
    .summary = "Natural logarithm: Y = ln(X)",
    .algorithm = "Y = ln(X) in REAL (float32) for X > 0. X <= 0 has no logarithm: Y = -3.40282e38 (the limit of "
                 "ln X as X falls to 0) and QF = 1. Assumption (no public text): the substitute value and the "
                 "flag output QF.",
    .pins = {in("X", DataType::REAL, 1, "", "input, X > 0"), out("Y", DataType::REAL, "", "ln(X)"),
             out("QF", DataType::BOOL, "", "X <= 0: Y is the substitute value")},
})};

}  // namespace
}  // namespace fbc::blocks
