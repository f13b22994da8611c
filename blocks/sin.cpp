// SIN: Sine: Y = sin(X).
#include <cmath>

#include "blocks/unary.hpp"

namespace fbc::blocks {
namespace {

float f(float x) { return std::sin(x); }

const BlockRegistration reg{unary_type<f>({
    .name = "SIN",
    .summary = "Sine: Y = sin(X)",
    .algorithm = "Y = sin(X) in REAL (float32). Assumption (no public text): X is in radians.",
    .x_unit = "rad",
    .x_doc = "angle",
    .y_unit = "",
    .y_doc = "sine",
})};

}  // namespace
}  // namespace fbc::blocks
