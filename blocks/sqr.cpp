// SQR: square root, 0 for a negative input (the algorithm is in sqr.hpp).
#include "blocks/sqr.hpp"

namespace fbc::blocks::sqr {
namespace {

const BlockRegistration reg{stateless<step>({
    .name = "SQR",
    .family = "arithmetic",
    .summary = "Square root: Y = √X",
    .algorithm = "Y = √X in REAL (float32, correctly rounded). X < 0 gives the substitute value Y = 0 (DCC rule: "
                 "no result is NaN).",
    .pins = {in("X", DataType::REAL, 0, "", "radicand"), out("Y", DataType::REAL, "", "square root")},
    .native = {{step, "blocks/sqr.hpp", "fbc::blocks::sqr::step"}},
})};

}  // namespace
}  // namespace fbc::blocks::sqr
