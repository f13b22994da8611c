// R_I: Conversion REAL to INT.
#include "blocks/convert.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{convert_type<DataType::REAL, DataType::INT>({
    .name = "R_I",
    .summary = "Conversion REAL to INT",
    .algorithm = "Y = X truncated toward 0 (the fractional part is cut off, not rounded); X beyond -32768..32767 saturates at the range limit and sets QF. Assumption (no public text found): truncation rather than rounding.",
})};

}  // namespace
}  // namespace fbc::blocks
