// LN: natural logarithm (the algorithm is in ln.hpp).
#include "blocks/ln.hpp"

namespace fbc::blocks::ln {
namespace {

const BlockRegistration reg{stateless<step>({
    .name = "LN",
    .family = "trigonometric",
    .summary = "Natural logarithm: Y = ln(X)",
    .algorithm = "Y = ln(X) in REAL (float32) for X > 0. X <= 0 has no logarithm: Y = -3.40282e38 (the limit of "
                 "ln X as X falls to 0) and QF = 1. Assumption (no public text): the substitute value and the "
                 "flag output QF.",
    .pins = {in("X", DataType::REAL, 1, "", "input, X > 0"), out("Y", DataType::REAL, "", "ln(X)"),
             out("QF", DataType::BOOL, "", "X <= 0: Y is the substitute value")},
    .native = {{step, "blocks/ln.hpp", "fbc::blocks::ln::step"}},
})};

}  // namespace
}  // namespace fbc::blocks::ln
