// LR_R: LREAL to REAL, the nearest float32, saturated beyond its range (the algorithm is in lr_r.hpp).
#include "blocks/lr_r.hpp"

namespace fbc::blocks::lr_r {
namespace {

const BlockRegistration reg{stateless<step>({
    .name = "LR_R",
    .family = "conversion",
    .summary = "Conversion LREAL to REAL",
    .algorithm = "Y = X rounded to the nearest float32. |X| beyond the largest REAL saturates at ±3.4028235e38 and "
                 "sets QF; NaN gives the substitute value 0 and sets QF (DCC rule: no REAL result is NaN or INF). "
                 "Assumption: DCC names its LREAL blocks with the postfix _LR; no public text names this conversion "
                 "block.",
    .pins = {in("X", DataType::LREAL, 0, "", "input"), out("Y", DataType::REAL, "", "X as REAL").unit_as("X"),
             out("QF", DataType::BOOL, "", "X beyond the range of REAL (or NaN): Y saturated (or 0)")},
    .native = {{step, "blocks/lr_r.hpp", "fbc::blocks::lr_r::step"}},
})};

}  // namespace
}  // namespace fbc::blocks::lr_r
