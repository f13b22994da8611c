// DEZ: dead zone (the algorithm is in dez.hpp).
#include "blocks/dez.hpp"

namespace fbc::blocks::dez {
namespace {

const BlockRegistration reg{stateless<step>({
    .name = "DEZ",
    .family = "closed-loop",
    .summary = "Dead zone: Y = 0 for |X| <= TH, else X shifted towards 0 by TH",
    .algorithm = "Y = X - TH for X > TH, Y = X + TH for X < -TH, Y = 0 for -TH <= X <= TH, in REAL; a negative "
                 "TH counts as 0. The characteristic is continuous. Assumption (no public text): the threshold "
                 "connector TH and the shifted characteristic.",
    .pins = {in("X", DataType::REAL, 0, "", "input"),
             in("TH", DataType::REAL, 0, "", "half width of the dead zone, TH >= 0").range(0, kRealMax),
             out("Y", DataType::REAL, "", "output").unit_as("X TH")},
    .native = {{step, "blocks/dez.hpp", "fbc::blocks::dez::step"}},
})};

}  // namespace
}  // namespace fbc::blocks::dez
