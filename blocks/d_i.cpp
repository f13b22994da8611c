// D_I: Conversion DINT to INT.
#include "blocks/convert.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{convert_type<DataType::DINT, DataType::INT>({
    .name = "D_I",
    .summary = "Conversion DINT to INT",
    .algorithm = "Y = X; X beyond -32768..32767 saturates at the range limit and sets QF (DCC integer rule).",
})};

}  // namespace
}  // namespace fbc::blocks
