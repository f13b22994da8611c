// R_D: Conversion REAL to DINT.
#include "blocks/convert.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{convert_type<DataType::REAL, DataType::DINT>({
    .name = "R_D",
    .summary = "Conversion REAL to DINT",
    .algorithm = "Y = X truncated toward 0 (the fractional part is cut off, not rounded); X beyond -2147483648..2147483647 saturates at the range limit and sets QF. Assumption (no public text found): truncation rather than rounding.",
})};

}  // namespace
}  // namespace fbc::blocks
