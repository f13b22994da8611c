// LIM, LIM_I, LIM_D: limiter (the algorithm is in lim.hpp).
#include "blocks/lim.hpp"

namespace fbc::blocks::lim {
namespace {

std::vector<PinSpec> pins(DataType t) {
  return {in("X", t, 0, "", "input"), in("LU", t, type_max(t), "", "upper limit"),
          in("LL", t, type_min(t), "", "lower limit"), out("Y", t, "", "output").unit_as("X LU LL"),
          out("QU", DataType::BOOL, "", "X is at or above LU"), out("QL", DataType::BOOL, "", "X is at or below LL")};
}

constexpr std::string_view kAlgo =
    "Y = X if LL < X < LU; Y = LU and QU = 1 if X >= LU; Y = LL and QL = 1 if X <= LL. If LL >= LU then Y = LU "
    "and both flags are 1.";

constexpr TypedText kText{.family = "closed-loop",
                             .summary = "Limiter: Y = X limited to LL <= Y <= LU",
                             .real_algorithm = kAlgo,
                             .int_algorithm = kAlgo};

const TypedRegistration reg{{"LIM", "LIM_I", "LIM_D"},
                            {step<DataType::REAL>, step<DataType::INT>, step<DataType::DINT>},
                            kText,
                            pins,
                            nullptr,
                            {{step<DataType::REAL>, "blocks/lim.hpp", "fbc::blocks::lim::step<fbc::DataType::REAL>"},
                             {step<DataType::INT>, "blocks/lim.hpp", "fbc::blocks::lim::step<fbc::DataType::INT>"},
                             {step<DataType::DINT>, "blocks/lim.hpp", "fbc::blocks::lim::step<fbc::DataType::DINT>"}}};

const MoreIntegerRegistration more{{"LIM_SI", "LIM_US", "LIM_UI", "LIM_UD"},
                                   {step<DataType::SINT>, step<DataType::USINT>, step<DataType::UINT>, step<DataType::UDINT>},
                                   kText,
                                   pins,
                                   {"fbc::blocks::lim::step<fbc::DataType::SINT>", "fbc::blocks::lim::step<fbc::DataType::USINT>", "fbc::blocks::lim::step<fbc::DataType::UINT>", "fbc::blocks::lim::step<fbc::DataType::UDINT>"},
                                   "blocks/lim.hpp"};

}  // namespace
}  // namespace fbc::blocks::lim
