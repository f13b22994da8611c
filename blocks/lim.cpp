// LIM, LIM_I, LIM_D: limiter (the algorithm is in lim.hpp).
#include "blocks/lim.hpp"

namespace fbc::blocks::lim {
namespace {

std::vector<PinSpec> pins(DataType t) {
  return {in("X", t, 0, "", "input"), in("LU", t, type_max(t), "", "upper limit"),
          in("LL", t, type_min(t), "", "lower limit"), out("Y", t, "", "output"),
          out("QU", DataType::BOOL, "", "X is at or above LU"), out("QL", DataType::BOOL, "", "X is at or below LL")};
}

constexpr std::string_view kAlgo =
    "Y = X if LL < X < LU; Y = LU and QU = 1 if X >= LU; Y = LL and QL = 1 if X <= LL. If LL >= LU then Y = LU "
    "and both flags are 1.";

const TypedRegistration reg{{"LIM", "LIM_I", "LIM_D"},
                            {step<DataType::REAL>, step<DataType::INT>, step<DataType::DINT>},
                            {.family = "closed-loop",
                             .summary = "Limiter: Y = X limited to LL <= Y <= LU",
                             .real_algorithm = kAlgo,
                             .int_algorithm = kAlgo},
                            pins,
                            nullptr,
                            {{step<DataType::REAL>, "blocks/lim.hpp", "fbc::blocks::lim::step<fbc::DataType::REAL>"},
                             {step<DataType::INT>, "blocks/lim.hpp", "fbc::blocks::lim::step<fbc::DataType::INT>"},
                             {step<DataType::DINT>, "blocks/lim.hpp", "fbc::blocks::lim::step<fbc::DataType::DINT>"}}};

}  // namespace
}  // namespace fbc::blocks::lim
