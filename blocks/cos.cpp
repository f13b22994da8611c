// COS: Cosine: Y = cos(X).
#include <cmath>

#include "blocks/unary.hpp"

namespace fbc::blocks {
namespace {

float f(float x) { return std::cos(x); }

const BlockRegistration reg{unary_type<f>({
    .name = "COS",
    .summary = "Cosine: Y = cos(X)",
    .algorithm = "Y = cos(X) in REAL (float32). Assumption (no public text): X is in radians.",
    .x_unit = "rad",
    .x_doc = "angle",
    .y_unit = "",
    .y_doc = "cosine",
})};

}  // namespace
}  // namespace fbc::blocks
