// ADD, ADD_I, ADD_D: sum of four inputs.
#include "blocks/typed.hpp"

namespace fbc::blocks {
namespace {

enum : int { X1, X2, X3, X4, Y, QF };

template <DataType T> void step(BlockIo& io) {
  if constexpr (T == DataType::REAL) {
    put<T>(io, Y, io.real(X1) + io.real(X2) + io.real(X3) + io.real(X4));
  } else {
    const std::int64_t s = std::int64_t{get<T>(io, X1)} + get<T>(io, X2) + get<T>(io, X3) + get<T>(io, X4);
    const auto r = saturate<T>(s);
    put<T>(io, Y, r.value);
    io.set_bool(QF, r.overflow);
  }
}

// X3 = X4 = +0, as most adders in a chart have them: (X1 + X2) + 0 gives the
// same bits as ((X1 + X2) + 0) + 0 (adding +0 turns −0 into +0; a second time
// changes nothing) with one dependent add fewer.
void add2(BlockIo& io) { put<DataType::REAL>(io, Y, (io.real(X1) + io.real(X2)) + 0.0f); }

BlockFn specialize(const FixedInputs& f) { return f.fixed_at(X3, 0.0) && f.fixed_at(X4, 0.0) ? add2 : nullptr; }

std::vector<PinSpec> pins(DataType t) {
  return nary_pins(t, 0, {"summand 1", "summand 2", "summand 3", "summand 4"}, "sum");
}

const TypedRegistration reg{
    {"ADD", "ADD_I", "ADD_D"},
    {step<DataType::REAL>, step<DataType::INT>, step<DataType::DINT>},
    {.family = "arithmetic",
     .summary = "Adder: Y = X1 + X2 + X3 + X4",
     .real_algorithm = "Y = X1 + X2 + X3 + X4 in REAL (float32), summed left to right; overflow saturates at "
                       "±3.40282e38. Unused inputs default to 0.",
     .int_algorithm = "Y = X1 + X2 + X3 + X4, summed exactly and then saturated at the range limits of the type; "
                      "QF = 1 while Y is saturated (DCC integer rule). Unused inputs default to 0."},
    pins,
    specialize};

}  // namespace
}  // namespace fbc::blocks
