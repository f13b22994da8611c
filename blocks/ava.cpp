// AVA, AVA_I, AVA_D: absolute value with sign.
#include <cmath>

#include "blocks/typed.hpp"

namespace fbc::blocks {
namespace {

enum : int { X, Y, SN, QF };

template <DataType T> void step(BlockIo& io) {
  const value_t<T> x = get<T>(io, X);
  io.set_bool(SN, x < 0);
  if constexpr (T == DataType::REAL) {
    put<T>(io, Y, std::fabs(x));
  } else {
    const auto r = saturate<T>(x < 0 ? -std::int64_t{x} : std::int64_t{x});  // |MIN| does not fit
    put<T>(io, Y, r.value);
    io.set_bool(QF, r.overflow);
  }
}

std::vector<PinSpec> pins(DataType t) {
  return with_qf(t,
                 {in("X", t, 0, "", "input"), out("Y", t, "", "absolute value |X|"),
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
    pins};

}  // namespace
}  // namespace fbc::blocks
