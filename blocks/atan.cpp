// ATAN: Arc tangent: Y = arctan(X).
#include "blocks/unary.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{unary_type<atan_f>({
    .name = "ATAN",
    .summary = "Arc tangent: Y = arctan(X)",
    .algorithm = "Y = arctan(X) in REAL (float32), -π/2 < Y < π/2. Assumption (no public text): Y is in radians.",
    .x_unit = "",
    .x_doc = "input",
    .y_unit = "rad",
    .y_doc = "angle",
    .native = "fbc::blocks::unary_step<&fbc::blocks::atan_f>",
})};

}  // namespace
}  // namespace fbc::blocks
