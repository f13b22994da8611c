// R_LR: REAL to LREAL, exact (the algorithm is in r_lr.hpp). The compiler's type-mismatch message names it.
#include "blocks/r_lr.hpp"

namespace fbc::blocks::r_lr {
namespace {

const BlockRegistration reg{stateless<step>({
    .name = "R_LR",
    .family = "conversion",
    .summary = "Conversion REAL to LREAL",
    .algorithm = "Y = X, exact: every float32 is a float64. Assumption: DCC names its LREAL blocks with the "
                 "postfix _LR; no public text names this conversion block.",
    .pins = {in("X", DataType::REAL, 0, "", "input"), out("Y", DataType::LREAL, "", "X as LREAL").unit_as("X")},
    .native = {{step, "blocks/r_lr.hpp", "fbc::blocks::r_lr::step"}},
})};

}  // namespace
}  // namespace fbc::blocks::r_lr
