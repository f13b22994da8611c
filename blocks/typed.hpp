// Helpers shared by the typed variants of one algorithm (ADD / ADD_I / ADD_D ...):
// connector access by DataType, and the DCC integer rule "overflow saturates at
// the range limit and is flagged".
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {

template <DataType T> using value_t = typename cpp_type<T>::type;

template <DataType T> value_t<T> get(const BlockIo& io, int p) { return io.value<T>(p); }

// REAL values pass the NaN/INF guard on the way out.
template <DataType T> void put(const BlockIo& io, int p, value_t<T> v) {
  if constexpr (T == DataType::REAL) io.set_real(p, finite(v));
  else io.put<T>(p, v);
}

template <DataType T> struct Saturated {
  value_t<T> value;
  bool overflow;  // the exact result lay outside the type's range
};

// An exact integer result (INT and DINT results fit int64) saturated to T.
template <DataType T> Saturated<T> saturate(std::int64_t v) {
  using L = std::numeric_limits<value_t<T>>;
  if (v > L::max()) return {L::max(), true};
  if (v < L::min()) return {L::min(), true};
  return {static_cast<value_t<T>>(v), false};
}

inline constexpr bool is_int_type(DataType t) { return is_arith_integer(t); }

// The integer forms add the overflow flag QF as their last connector.
inline std::vector<PinSpec> with_qf(DataType t, std::vector<PinSpec> pins,
                                    std::string_view doc = "overflow: Y saturated at the range limit") {
  if (is_int_type(t)) pins.push_back(out("QF", DataType::BOOL, "", doc));
  return pins;
}

// The connector layout of the n-ary DCC blocks: X1..X4 of type T, Y of type T,
// and for INT/DINT the overflow flag QF.
inline std::vector<PinSpec> nary_pins(DataType t, double def, const std::array<std::string_view, 4>& docs,
                                      std::string_view ydoc,
                                      std::string_view qf_doc = "overflow: Y saturated at the range limit",
                                      bool y_takes_inputs_unit = true) {
  return with_qf(t,
                 {in("X1", t, def, "", docs[0]), in("X2", t, def, "", docs[1]), in("X3", t, def, "", docs[2]),
                  in("X4", t, def, "", docs[3]), y_takes_inputs_unit ? out("Y", t, "", ydoc).unit_as("X1 X2 X3 X4") : out("Y", t, "", ydoc)},
                 qf_doc);
}

struct TypedText {
  std::string_view family, summary;
  std::string_view real_algorithm;  // the REAL form
  std::string_view int_algorithm;   // the INT and DINT forms
};

// Registers the REAL, INT and DINT forms of one stateless algorithm
// (e.g. ADD, ADD_I, ADD_D): steps and names in that order.
struct TypedRegistration {
  // real_specialize: BlockType::specialize of the REAL form, if it has one.
  // native: the steps native code can inline; each form takes its own step's
  // entry, the REAL form also those of the steps its specialize picks.
  TypedRegistration(const std::array<std::string_view, 3>& names, const std::array<BlockFn, 3>& steps,
                    const TypedText& text, std::vector<PinSpec> (*pins)(DataType),
                    BlockFn (*real_specialize)(const FixedInputs&) = nullptr,
                    const std::vector<NativeStep>& native = {}) {
    constexpr std::array<DataType, 3> kTypes = {DataType::REAL, DataType::INT, DataType::DINT};
    for (std::size_t k = 0; k < kTypes.size(); ++k) {
      BlockType t{.name = names[k],
                  .family = text.family,
                  .summary = text.summary,
                  .algorithm = k == 0 ? text.real_algorithm : text.int_algorithm,
                  .pins = pins(kTypes[k])};
      t.step = steps[k];
      if (k == 0) t.specialize = real_specialize;
      for (const NativeStep& n : native) {
        const bool own = n.fn == steps[k];
        const bool specialised = k == 0 && n.fn != steps[0] && n.fn != steps[1] && n.fn != steps[2];
        if (own || specialised) t.native.push_back(n);
      }
      BlockRegistration{std::move(t)};
    }
  }
};

// The forms of one algorithm for the integer types DCC's naming table adds beyond INT and DINT
// (07/2016, 2.3, p. 19): _SI (SINT), _US (USINT), _UI (UINT), _UD (UDINT), in that order. Which
// blocks DCC's library has in which of these types no retrievable page says, so each says so.
inline constexpr std::array<DataType, 4> kMoreIntegers = {DataType::SINT, DataType::USINT, DataType::UINT,
                                                          DataType::UDINT};
inline constexpr std::string_view kMoreIntegersSource =
    "the type's name and data type follow the postfix table of Beschreibung der DCC-Standardbausteine, "
    "Funktionshandbuch 07/2016, 2.3, p. 19, and its integer overflow and division rules the same manual, 10/2008, "
    "1.6, p. 21; that DCC's library has this form, and its connectors, are assumed from the INT form";

struct MoreIntegerRegistration {
  // names: the forms for kMoreIntegers; steps: their steps; native: their inlinable steps.
  MoreIntegerRegistration(const std::array<std::string_view, 4>& names, const std::array<BlockFn, 4>& steps,
                          const TypedText& text, std::vector<PinSpec> (*pins)(DataType),
                          const std::array<std::string_view, 4>& native, std::string_view header) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      BlockType t{.name = names[k],
                  .family = text.family,
                  .summary = text.summary,
                  .algorithm = text.int_algorithm,
                  .assumed_basis = kMoreIntegersSource,
                  .pins = pins(kMoreIntegers[k])};
      t.step = steps[k];
      t.native = {{steps[k], header, native[k]}};
      BlockRegistration{std::move(t)};
    }
  }
};

}  // namespace fbc::blocks
