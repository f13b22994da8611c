// AVA, AVA_I, AVA_D: absolute value with sign (the algorithm is in ava.hpp).
#include "blocks/ava.hpp"

namespace fbc::blocks::ava {
namespace {

std::vector<PinSpec> pins(DataType t) {
  return with_qf(t,
                 {in("X", t, 0, "", "input"), out("Y", t, "", "absolute value |X|").unit_as("X"),
                  out("SN", DataType::BOOL, "", "sign: 1 if X < 0")},
                 "overflow: |X| saturated at the range maximum");
}

const TypedRegistration reg{
    {"AVA", "AVA_I", "AVA_D"},
    {step<DataType::REAL>, step<DataType::INT>, step<DataType::DINT>},
    {.family = "arithmetic",
     .summary = "Absolute value with sign evaluation: Y = |X|, SN = (X < 0)",
     .real_algorithm = "Y = |X| in REAL, SN = 1 if X < 0 (-0.0 counts as 0).",
     .int_algorithm = "Y = |X|, SN = 1 if X < 0. |range minimum| does not fit the type: Y saturates at the range "
                      "maximum and QF = 1 (DCC integer rule)."},
    pins,
    nullptr,
    {{step<DataType::REAL>, "blocks/ava.hpp", "fbc::blocks::ava::step<fbc::DataType::REAL>"},
     {step<DataType::INT>, "blocks/ava.hpp", "fbc::blocks::ava::step<fbc::DataType::INT>"},
     {step<DataType::DINT>, "blocks/ava.hpp", "fbc::blocks::ava::step<fbc::DataType::DINT>"}}};

}  // namespace
}  // namespace fbc::blocks::ava
