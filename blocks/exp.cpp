// EXP: Exponential function: Y = e^X.
#include <cmath>

#include "blocks/unary.hpp"

namespace fbc::blocks {
namespace {

float f(float x) { return std::exp(x); }

const BlockRegistration reg{unary_type<f>({
    .name = "EXP",
    .summary = "Exponential function: Y = e^X",
    .algorithm = "Y = e^X in REAL (float32); X > 88.72 overflows the REAL range and saturates at 3.40282e38, as in ADD.",
    .x_unit = "",
    .x_doc = "exponent",
    .y_unit = "",
    .y_doc = "e^X",
})};

}  // namespace
}  // namespace fbc::blocks
