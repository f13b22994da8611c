// DEZ: dead zone.
#include <algorithm>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { X, TH, Y };

void step(BlockIo& io) {
  const float x = io.real(X);
  const float th = std::max(io.real(TH), 0.0f);
  io.set_real(Y, x > th ? x - th : x < -th ? x + th : 0.0f);
}

const BlockRegistration reg{stateless<step>({
    .name = "DEZ",
    .family = "closed-loop",
    .summary = "Dead zone: Y = 0 for |X| <= TH, else X shifted towards 0 by TH",
    .algorithm = "Y = X - TH for X > TH, Y = X + TH for X < -TH, Y = 0 for -TH <= X <= TH, in REAL; a negative "
                 "TH counts as 0. The characteristic is continuous. Assumption (no public text): the threshold "
                 "connector TH and the shifted characteristic.",
    .pins = {in("X", DataType::REAL, 0, "", "input"),
             in("TH", DataType::REAL, 0, "", "half width of the dead zone, TH >= 0").range(0, kRealMax),
             out("Y", DataType::REAL, "", "output")},
})};

}  // namespace
}  // namespace fbc::blocks
