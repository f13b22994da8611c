// LIM: limiter.
#include <limits>

#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { X, LU, LL, Y, QU, QL };
constexpr double kRealMax = std::numeric_limits<float>::max();

void step(BlockIo& io) {
  const float x = io.real(X), lu = io.real(LU), ll = io.real(LL);
  float y = x;
  bool qu = false, ql = false;
  if (ll >= lu) {
    y = lu;
    qu = ql = true;
  } else if (x >= lu) {
    y = lu;
    qu = true;
  } else if (x <= ll) {
    y = ll;
    ql = true;
  }
  io.set_real(Y, y);
  io.set_bool(QU, qu);
  io.set_bool(QL, ql);
}

const BlockRegistration reg{stateless<step>({
    .name = "LIM",
    .family = "closed-loop",
    .summary = "Limiter: Y = X limited to LL <= Y <= LU",
    .algorithm = "Y = X if LL < X < LU; Y = LU and QU = 1 if X >= LU; Y = LL and QL = 1 if X <= LL. "
                 "If LL >= LU then Y = LU and both flags are 1.",
    .pins = {in("X", DataType::REAL, 0, "", "input"), in("LU", DataType::REAL, kRealMax, "", "upper limit"),
             in("LL", DataType::REAL, -kRealMax, "", "lower limit"), out("Y", DataType::REAL, "", "output"),
             out("QU", DataType::BOOL, "", "X is at or above LU"),
             out("QL", DataType::BOOL, "", "X is at or below LL")},
})};

}  // namespace
}  // namespace fbc::blocks
