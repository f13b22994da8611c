// The type conversion blocks (R_I, I_R, R_D, D_R, I_D, D_I): X of one type in,
// Y of another out; a narrowing conversion saturates and flags QF.
#pragma once

#include <cmath>
#include <string>

#include "blocks/typed.hpp"

namespace fbc::blocks {

inline constexpr bool narrows(DataType from, DataType to) {
  return (from == DataType::REAL && to != DataType::REAL) || (from == DataType::DINT && to == DataType::INT);
}

template <DataType From, DataType To> void convert_step(BlockIo& io) {
  enum : int { X, Y, QF };
  const value_t<From> x = get<From>(io, X);
  if constexpr (To == DataType::REAL) {
    put<To>(io, Y, static_cast<float>(x));  // nearest float32: a DINT above 2^24 may round
  } else if constexpr (From == DataType::REAL) {
    using L = std::numeric_limits<value_t<To>>;
    // -2^(n-1) and 2^(n-1) are exact in float32, so the comparisons are exact.
    constexpr float kLow = static_cast<float>(L::min()), kHigh = -static_cast<float>(L::min());
    const float t = std::trunc(x);
    const bool low = t < kLow, high = t >= kHigh;
    put<To>(io, Y, low ? L::min() : high ? L::max() : static_cast<value_t<To>>(t));
    io.set_bool(QF, low || high);
  } else {
    const auto r = saturate<To>(x);
    put<To>(io, Y, r.value);
    if constexpr (narrows(From, To)) io.set_bool(QF, r.overflow);
  }
}

struct ConvertText {
  std::string_view name, summary, algorithm;
};

template <DataType From, DataType To> BlockType convert_type(const ConvertText& t) {
  std::vector<PinSpec> pins{in("X", From, 0, "", "input"), out("Y", To, "", "converted input").unit_as("X")};
  if (narrows(From, To)) pins.push_back(out("QF", DataType::BOOL, "", "X beyond the range of Y: Y saturated"));
  BlockType b = stateless<convert_step<From, To>>({
      .name = t.name,
      .family = "conversion",
      .summary = t.summary,
      .algorithm = t.algorithm,
      .pins = std::move(pins),
  });
  // Its name for native code, made once per conversion (a registered type lives as long as the program).
  static const std::string native = "fbc::blocks::convert_step<fbc::DataType::" + std::string(type_name(From)) +
                                    ", fbc::DataType::" + std::string(type_name(To)) + ">";
  b.native = {{convert_step<From, To>, "blocks/convert.hpp", native}};
  return b;
}

}  // namespace fbc::blocks
