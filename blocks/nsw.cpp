// NSW, NSW_I, NSW_D: numeric changeover switch (the algorithm is in nsw.hpp).
#include "blocks/nsw.hpp"

namespace fbc::blocks::nsw {
namespace {

std::vector<PinSpec> pins(DataType t) {
  return {in("X0", t, 0, "", "output while I = 0"), in("X1", t, 0, "", "output while I = 1"),
          in("I", DataType::BOOL, 0, "", "switch setting"), out("Y", t, "", "selected input").unit_as("X0 X1")};
}

constexpr std::string_view kAlgo = "Y = X0 while I = 0, Y = X1 while I = 1.";

constexpr TypedText kText{.family = "switching",
                             .summary = "Numeric switch: Y = X0 or X1 by I",
                             .real_algorithm = kAlgo,
                             .int_algorithm = kAlgo};

const TypedRegistration reg{{"NSW", "NSW_I", "NSW_D"},
                            {step<DataType::REAL>, step<DataType::INT>, step<DataType::DINT>},
                            kText,
                            pins,
                            nullptr,
                            {{step<DataType::REAL>, "blocks/nsw.hpp", "fbc::blocks::nsw::step<fbc::DataType::REAL>"},
                             {step<DataType::INT>, "blocks/nsw.hpp", "fbc::blocks::nsw::step<fbc::DataType::INT>"},
                             {step<DataType::DINT>, "blocks/nsw.hpp", "fbc::blocks::nsw::step<fbc::DataType::DINT>"}}};

const MoreIntegerRegistration more{{"NSW_SI", "NSW_US", "NSW_UI", "NSW_UD"},
                                   {step<DataType::SINT>, step<DataType::USINT>, step<DataType::UINT>, step<DataType::UDINT>},
                                   kText,
                                   pins,
                                   {"fbc::blocks::nsw::step<fbc::DataType::SINT>", "fbc::blocks::nsw::step<fbc::DataType::USINT>", "fbc::blocks::nsw::step<fbc::DataType::UINT>", "fbc::blocks::nsw::step<fbc::DataType::UDINT>"},
                                   "blocks/nsw.hpp"};

}  // namespace
}  // namespace fbc::blocks::nsw
