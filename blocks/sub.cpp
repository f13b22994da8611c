// SUB, SUB_I, SUB_D: difference of two inputs (the algorithm is in sub.hpp).
#include "blocks/sub.hpp"

namespace fbc::blocks::sub {
namespace {

std::vector<PinSpec> pins(DataType t) {
  return with_qf(t, {in("X1", t, 0, "", "minuend"), in("X2", t, 0, "", "subtrahend"), out("Y", t, "", "difference").unit_as("X1 X2")});
}

constexpr TypedText kText{.family = "arithmetic",
     .summary = "Subtractor: Y = X1 - X2",
     .real_algorithm = "Y = X1 - X2 in REAL (float32); overflow saturates at ±3.40282e38.",
     .int_algorithm = "Y = X1 - X2, computed exactly and then saturated at the range limits of the type; QF = 1 "
                      "while Y is saturated (DCC integer rule)."};

const TypedRegistration reg{
    {"SUB", "SUB_I", "SUB_D"},
    {step<DataType::REAL>, step<DataType::INT>, step<DataType::DINT>},
    kText,
    pins,
    nullptr,
    {{step<DataType::REAL>, "blocks/sub.hpp", "fbc::blocks::sub::step<fbc::DataType::REAL>"},
     {step<DataType::INT>, "blocks/sub.hpp", "fbc::blocks::sub::step<fbc::DataType::INT>"},
     {step<DataType::DINT>, "blocks/sub.hpp", "fbc::blocks::sub::step<fbc::DataType::DINT>"}}};

const MoreIntegerRegistration more{{"SUB_SI", "SUB_US", "SUB_UI", "SUB_UD"},
                                   {step<DataType::SINT>, step<DataType::USINT>, step<DataType::UINT>, step<DataType::UDINT>},
                                   kText,
                                   pins,
                                   {"fbc::blocks::sub::step<fbc::DataType::SINT>", "fbc::blocks::sub::step<fbc::DataType::USINT>", "fbc::blocks::sub::step<fbc::DataType::UINT>", "fbc::blocks::sub::step<fbc::DataType::UDINT>"},
                                   "blocks/sub.hpp"};

}  // namespace
}  // namespace fbc::blocks::sub
