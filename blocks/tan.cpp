// TAN: Tangent: Y = tan(X).
#include <cmath>

#include "blocks/unary.hpp"

namespace fbc::blocks {
namespace {

float f(float x) { return std::tan(x); }

const BlockRegistration reg{unary_type<f>({
    .name = "TAN",
    .summary = "Tangent: Y = tan(X)",
    .algorithm = "Y = tan(X) in REAL (float32). Assumption (no public text): X is in radians. No float32 angle is exactly ±π/2, so Y stays finite; it is limited to ±3.40282e38 all the same.",
    .x_unit = "rad",
    .x_doc = "angle",
    .y_unit = "",
    .y_doc = "tangent",
})};

}  // namespace
}  // namespace fbc::blocks
