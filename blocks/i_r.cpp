// I_R: Conversion INT to REAL.
#include "blocks/convert.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{convert_type<DataType::INT, DataType::REAL>({
    .name = "I_R",
    .summary = "Conversion INT to REAL",
    .algorithm = "Y = X; every INT is exact in REAL.",
})};

}  // namespace
}  // namespace fbc::blocks
