// MAS and MIS: the largest / smallest of four inputs, in each data type.
// The algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; mas.cpp and mis.cpp register the types.
#pragma once

#include <algorithm>
#include <string>

#include "blocks/typed.hpp"

namespace fbc::blocks {

template <DataType T, bool Max> void extremum_step(BlockIo& io) {
  value_t<T> y = get<T>(io, 0);
  for (int k = 1; k < 4; ++k) y = Max ? std::max(y, get<T>(io, k)) : std::min(y, get<T>(io, k));
  put<T>(io, 4, y);
}

// Unused inputs default to the far end of the range so that they never win.
template <bool Max> std::vector<PinSpec> extremum_pins(DataType t) {
  return nary_pins(t, Max ? type_min(t) : type_max(t), {"input 1", "input 2", "input 3", "input 4"},
                   Max ? "maximum" : "minimum");
}

template <bool Max> TypedRegistration register_extremum(const std::array<std::string_view, 3>& names) {
  constexpr std::string_view kAlgo =
      Max ? "Y = the largest of X1..X4. Assumption: unused inputs default to the range minimum of the type (DCC's "
            "defaults are not public), so that they never win."
          : "Y = the smallest of X1..X4. Assumption: unused inputs default to the range maximum of the type "
            "(DCC's defaults are not public), so that they never win.";
  constexpr std::array<BlockFn, 3> kSteps = {extremum_step<DataType::REAL, Max>, extremum_step<DataType::INT, Max>,
                                             extremum_step<DataType::DINT, Max>};
  // Their names for native code, made once per selector (a registered type lives as long as the program).
  const auto name = [](std::string_view type) {
    return "fbc::blocks::extremum_step<fbc::DataType::" + std::string(type) + (Max ? ", true>" : ", false>");
  };
  static const std::array<std::string, 3> native = {name("REAL"), name("INT"), name("DINT")};
  return TypedRegistration{
      names,
      kSteps,
      {.family = "arithmetic",
       .summary = Max ? "Maximum selector: Y = max(X1, X2, X3, X4)" : "Minimum selector: Y = min(X1, X2, X3, X4)",
       .real_algorithm = kAlgo,
       .int_algorithm = kAlgo},
      extremum_pins<Max>,
      nullptr,
      {{kSteps[0], "blocks/extremum.hpp", native[0]},
       {kSteps[1], "blocks/extremum.hpp", native[1]},
       {kSteps[2], "blocks/extremum.hpp", native[2]}}};
}

}  // namespace fbc::blocks
