// MUL, MUL_I, MUL_D: product of four inputs.
#include "blocks/typed.hpp"

namespace fbc::blocks {
namespace {

enum : int { X1, X2, X3, X4, Y, QF };

template <DataType T> void step(BlockIo& io) {
  if constexpr (T == DataType::REAL) {
    put<T>(io, Y, io.real(X1) * io.real(X2) * io.real(X3) * io.real(X4));
  } else {
    // With no factor 0 the magnitude never shrinks, so once past the range it
    // stays past: clamping the running product just beyond the range keeps it
    // in int64 and still gives the right sign and flag.
    constexpr std::int64_t kBeyond = std::int64_t{std::numeric_limits<value_t<T>>::max()} + 2;
    std::int64_t p = 1;
    for (int k = X1; k <= X4; ++k) {
      p *= get<T>(io, k);
      if (p > kBeyond) p = kBeyond;
      if (p < -kBeyond) p = -kBeyond;
    }
    const auto r = saturate<T>(p);
    put<T>(io, Y, r.value);
    io.set_bool(QF, r.overflow);
  }
}

// X3 = X4 = 1, as most multipliers in a chart have them: X1·X2 is exactly
// X1·X2·1·1, with two dependent multiplications fewer.
void mul2(BlockIo& io) { put<DataType::REAL>(io, Y, io.real(X1) * io.real(X2)); }

BlockFn specialize(const FixedInputs& f) { return f.fixed_at(X3, 1.0) && f.fixed_at(X4, 1.0) ? mul2 : nullptr; }

std::vector<PinSpec> pins(DataType t) {
  return nary_pins(t, 1, {"factor 1", "factor 2", "factor 3", "factor 4"}, "product");
}

const TypedRegistration reg{
    {"MUL", "MUL_I", "MUL_D"},
    {step<DataType::REAL>, step<DataType::INT>, step<DataType::DINT>},
    {.family = "arithmetic",
     .summary = "Multiplier: Y = X1 · X2 · X3 · X4",
     .real_algorithm = "Y = X1 · X2 · X3 · X4 in REAL (float32), left to right; overflow saturates at "
                       "±3.40282e38. Unused inputs default to 1.",
     .int_algorithm = "Y = X1 · X2 · X3 · X4, computed exactly and then saturated at the range limits of the "
                      "type; QF = 1 while Y is saturated (DCC integer rule). Unused inputs default to 1."},
    pins,
    specialize};

}  // namespace
}  // namespace fbc::blocks
