// MUL, MUL_I, MUL_D: product of four inputs (the algorithm is in mul.hpp).
#include "blocks/mul.hpp"

namespace fbc::blocks::mul {
namespace {

BlockFn specialize(const FixedInputs& f) { return f.fixed_at(X3, 1.0) && f.fixed_at(X4, 1.0) ? two : nullptr; }

std::vector<PinSpec> pins(DataType t) {
  return nary_pins(t, 1, {"factor 1", "factor 2", "factor 3", "factor 4"}, "product", "overflow: Y saturated at the range limit",
                   /*y_takes_inputs_unit=*/false);
}

constexpr TypedText kText{.family = "arithmetic",
     .summary = "Multiplier: Y = X1 · X2 · X3 · X4",
     .real_algorithm = "Y = X1 · X2 · X3 · X4 in REAL (float32), left to right; overflow saturates at "
                       "±3.40282e38. Unused inputs default to 1.",
     .int_algorithm = "Y = X1 · X2 · X3 · X4, computed exactly and then saturated at the range limits of the "
                      "type; QF = 1 while Y is saturated (DCC integer rule). Unused inputs default to 1."};

const TypedRegistration reg{
    {"MUL", "MUL_I", "MUL_D"},
    {step<DataType::REAL>, step<DataType::INT>, step<DataType::DINT>},
    kText,
    pins,
    specialize,
    {{step<DataType::REAL>, "blocks/mul.hpp", "fbc::blocks::mul::step<fbc::DataType::REAL>"},
     {step<DataType::INT>, "blocks/mul.hpp", "fbc::blocks::mul::step<fbc::DataType::INT>"},
     {step<DataType::DINT>, "blocks/mul.hpp", "fbc::blocks::mul::step<fbc::DataType::DINT>"},
     {two, "blocks/mul.hpp", "fbc::blocks::mul::two"}}};

const MoreIntegerRegistration more{{"MUL_SI", "MUL_US", "MUL_UI", "MUL_UD"},
                                   {step<DataType::SINT>, step<DataType::USINT>, step<DataType::UINT>, step<DataType::UDINT>},
                                   kText,
                                   pins,
                                   {"fbc::blocks::mul::step<fbc::DataType::SINT>", "fbc::blocks::mul::step<fbc::DataType::USINT>", "fbc::blocks::mul::step<fbc::DataType::UINT>", "fbc::blocks::mul::step<fbc::DataType::UDINT>"},
                                   "blocks/mul.hpp"};

}  // namespace
}  // namespace fbc::blocks::mul
