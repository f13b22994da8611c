// TAN: Tangent: Y = tan(X).
#include "blocks/unary.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{unary_type<tan_f>({
    .name = "TAN",
    .summary = "Tangent: Y = tan(X)",
    .algorithm = "Y = tan(X) in REAL (float32). Assumption (no public text): X is in radians. No float32 angle is exactly ±π/2, so Y stays finite; it is limited to ±3.40282e38 all the same.",
    .x_unit = "rad",
    .x_doc = "angle",
    .y_unit = "",
    .y_doc = "tangent",
    .native = "fbc::blocks::unary_step<&fbc::blocks::tan_f>",
})};

}  // namespace
}  // namespace fbc::blocks
