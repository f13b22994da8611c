// COS: Cosine: Y = cos(X).
#include "blocks/unary.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{unary_type<cos_f>({
    .name = "COS",
    .summary = "Cosine: Y = cos(X)",
    .algorithm = "Y = cos(X) in REAL (float32). Assumption (no public text): X is in radians.",
    .x_unit = "rad",
    .x_doc = "angle",
    .y_unit = "",
    .y_doc = "cosine",
    .native = "fbc::blocks::unary_step<&fbc::blocks::cos_f>",
})};

}  // namespace
}  // namespace fbc::blocks
