// DIV, DIV_I, DIV_D: quotient with remainder; division by zero never faults.
#include <cmath>

#include "blocks/typed.hpp"

namespace fbc::blocks {
namespace {

enum : int { X1, X2, Y, YIN, YMOD, QF };  // the integer forms have no YIN: indices below shift by one
enum : int { kIntYMOD = 3, kIntQF = 4 };

void step_real(BlockIo& io) {
  const float x1 = io.real(X1), x2 = io.real(X2);
  if (x2 == 0.0f) {
    io.set_bool(QF, true);
    if (x1 == 0.0f) return;  // 0/0: the outputs keep their values
    const float lim = x1 > 0.0f ? std::numeric_limits<float>::max() : -std::numeric_limits<float>::max();
    io.set_real(Y, lim);
    io.set_real(YIN, lim);
    io.set_real(YMOD, 0.0f);
    return;
  }
  const float q = x1 / x2;
  const float y = finite(q);
  io.set_real(Y, y);
  io.set_real(YIN, std::trunc(y));
  io.set_real(YMOD, std::fmod(x1, x2));  // exact, |YMOD| < |X2|, sign of X1
  io.set_bool(QF, y != q);
}

template <DataType T> void step_int(BlockIo& io) {
  const std::int64_t x1 = get<T>(io, X1), x2 = get<T>(io, X2);
  io.set_bool(kIntQF, x2 == 0);
  if (x2 == 0) {
    if (x1 == 0) return;  // 0/0: the outputs keep their values
    put<T>(io, Y, x1 > 0 ? std::numeric_limits<value_t<T>>::max() : std::numeric_limits<value_t<T>>::min());
    put<T>(io, kIntYMOD, 0);
    return;
  }
  const auto r = saturate<T>(x1 / x2);  // only MIN / -1 saturates
  put<T>(io, Y, r.value);
  put<T>(io, kIntYMOD, static_cast<value_t<T>>(x1 % x2));
  io.set_bool(kIntQF, r.overflow);
}

std::vector<PinSpec> pins(DataType t) {
  std::vector<PinSpec> p{in("X1", t, 0, "", "dividend"), in("X2", t, 1, "", "divisor"), out("Y", t, "", "quotient")};
  if (t == DataType::REAL) p.push_back(out("YIN", t, "", "integer part of the quotient"));
  p.push_back(out("YMOD", t, "", "remainder"));
  p.push_back(out("QF", DataType::BOOL, "", "division by zero or quotient saturated"));
  return p;
}

const TypedRegistration reg{
    {"DIV", "DIV_I", "DIV_D"},
    {step_real, step_int<DataType::INT>, step_int<DataType::DINT>},
    {.family = "arithmetic",
     .summary = "Divider: Y = X1 / X2 with remainder YMOD",
     .real_algorithm =
         "Y = X1 / X2 in REAL (float32); YIN = integer part of Y (truncated toward 0); YMOD = X1 mod X2 (the "
         "exact remainder, sign of X1, |YMOD| < |X2|). X2 = 0: Y = YIN = +3.40282e38 if X1 > 0, -3.40282e38 if "
         "X1 < 0, YMOD = 0; 0/0 leaves the outputs unchanged; QF = 1 in both cases (DCC rule). A quotient beyond "
         "the REAL range saturates at ±3.40282e38 and also sets QF. Assumption: the outputs YIN and YMOD and the "
         "default X2 = 1 are ours; no public text gives them.",
     .int_algorithm = "Y = X1 / X2 truncated toward 0, YMOD = X1 - Y·X2 (sign of X1). X2 = 0: Y = range maximum "
                      "if X1 > 0, range minimum if X1 < 0, YMOD = 0; 0/0 leaves the outputs unchanged; QF = 1 in "
                      "both cases (DCC integer rule). The one overflow, range minimum / -1, saturates at the "
                      "range maximum and sets QF."},
    pins};

}  // namespace
}  // namespace fbc::blocks
