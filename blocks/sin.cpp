// SIN: Sine: Y = sin(X).
#include "blocks/unary.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{unary_type<sin_f>({
    .name = "SIN",
    .summary = "Sine: Y = sin(X)",
    .algorithm = "Y = sin(X) in REAL (float32). Assumption (no public text): X is in radians.",
    .x_unit = "rad",
    .x_doc = "angle",
    .y_unit = "",
    .y_doc = "sine",
    .native = "fbc::blocks::unary_step<&fbc::blocks::sin_f>",
})};

}  // namespace
}  // namespace fbc::blocks
