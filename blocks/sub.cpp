// SUB, SUB_I, SUB_D: difference of two inputs.
#include "blocks/typed.hpp"

namespace fbc::blocks {
namespace {

enum : int { X1, X2, Y, QF };

template <DataType T> void step(BlockIo& io) {
  if constexpr (T == DataType::REAL) {
    put<T>(io, Y, io.real(X1) - io.real(X2));
  } else {
    const auto r = saturate<T>(std::int64_t{get<T>(io, X1)} - get<T>(io, X2));
    put<T>(io, Y, r.value);
    io.set_bool(QF, r.overflow);
  }
}

std::vector<PinSpec> pins(DataType t) {
  return with_qf(t, {in("X1", t, 0, "", "minuend"), in("X2", t, 0, "", "subtrahend"), out("Y", t, "", "difference")});
}

const TypedRegistration reg{
    {"SUB", "SUB_I", "SUB_D"},
    {step<DataType::REAL>, step<DataType::INT>, step<DataType::DINT>},
    {.family = "arithmetic",
     .summary = "Subtractor: Y = X1 - X2",
     .real_algorithm = "Y = X1 - X2 in REAL (float32); overflow saturates at ±3.40282e38.",
     .int_algorithm = "Y = X1 - X2, computed exactly and then saturated at the range limits of the type; QF = 1 "
                      "while Y is saturated (DCC integer rule)."},
    pins};

}  // namespace
}  // namespace fbc::blocks
