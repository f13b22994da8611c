// Numbers with physical units, as written in charts and on the command line.
// Inside the engine every value is in the unit its pin or parameter declares
// (SI: s, rad/s, N·m, kg·m²); other units (ms, µs, rpm, deg) are accepted at
// the user's edge and converted here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "engine/types.hpp"

namespace fbc {

struct Quantity {
  double value = 0;
  std::string_view unit;  // as written, empty if none
};

// Splits "21ms" / "0.021 s" / "-3" into number and unit. Rejects NaN, INF,
// overflow (1e400) and trailing garbage; on failure returns nullopt and says why.
std::optional<Quantity> parse_quantity(std::string_view text, std::string* why);

// A unit fbchart can convert: one of the spellings in docs/chart-format.md.
bool is_known_unit(std::string_view unit);
// For an unknown `unit`: "did you mean 'rpm'?", or the units there are.
std::string unknown_unit_hint(std::string_view unit);

// Converts q to the unit `target` (a pin's or parameter's unit). A bare number
// is taken as already in `target`. Fails when the units measure different things.
std::optional<double> convert_to(const Quantity& q, std::string_view target, std::string* why);

// The unit of a time integral (rad/s -> rad, m/s² -> m/s, 1/s -> "") or a time derivative (rad ->
// rad/s, m/s -> m/s²) of a value in `unit`; nullopt where fbchart knows no such unit (rpm·s).
std::optional<std::string> unit_times_second(std::string_view unit);
std::optional<std::string> unit_per_second(std::string_view unit);

// The SI unit a known unit converts to ("rpm" -> "rad/s", "ms" -> "s"); empty for an unknown one.
std::string_view si_unit(std::string_view unit);

// 1 `from` in `to` (1 rpm = 0.10472 rad/s), where both measure the same; else nullopt.
std::optional<double> unit_factor(std::string_view from, std::string_view to);

// A literal for a signal of type t in unit `unit`: range-checked, integers exact,
// BOOL as 0/1/true/false. Returns the value as double (exact for every type).
std::optional<double> parse_literal(std::string_view text, DataType t, std::string_view unit, std::string* why);

// A time span in whole nanoseconds: "1ms", "250us", "125µs", "2s". A unit is required.
std::optional<std::int64_t> parse_duration_ns(std::string_view text, std::string* why);

// "1 ms", "250 µs", "2 s": the shortest exact way to write a span.
std::string format_duration(std::int64_t ns);

// For a span that is no whole multiple of base: "nearest: 125 µs or 250 µs" (only the first multiple
// where the span is below it).
std::string nearest_multiples(std::int64_t ns, std::int64_t base);

}  // namespace fbc
