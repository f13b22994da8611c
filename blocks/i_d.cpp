// I_D: Conversion INT to DINT.
#include "blocks/convert.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{convert_type<DataType::INT, DataType::DINT>({
    .name = "I_D",
    .summary = "Conversion INT to DINT",
    .algorithm = "Y = X; every INT is a DINT.",
})};

}  // namespace
}  // namespace fbc::blocks
