// D_R: Conversion DINT to REAL.
#include "blocks/convert.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{convert_type<DataType::DINT, DataType::REAL>({
    .name = "D_R",
    .summary = "Conversion DINT to REAL",
    .algorithm = "Y = X rounded to the nearest float32: above 2^24 = 16777216 not every DINT is a REAL, e.g. 16777217 gives 16777216.",
})};

}  // namespace
}  // namespace fbc::blocks
