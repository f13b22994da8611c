#include "engine/units.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "engine/text.hpp"

namespace fbc {

namespace {

struct UnitDef {
  std::string_view name;
  std::string_view si;  // the SI unit it converts to
  double factor;        // value_in_si = value * factor
};

constexpr double kRpm = 2 * std::numbers::pi / 60;
constexpr double kDeg = std::numbers::pi / 180;

// Spellings a drive engineer types; the first of each SI group is canonical.
constexpr std::array<UnitDef, 49> kUnits = {{
    {"s", "s", 1},
    {"ms", "s", 1e-3},
    {"us", "s", 1e-6},
    {"µs", "s", 1e-6},
    {"ns", "s", 1e-9},
    {"min", "s", 60},
    {"rad/s", "rad/s", 1},
    {"rpm", "rad/s", kRpm},
    {"1/min", "rad/s", kRpm},
    {"rad", "rad", 1},
    {"rev", "rad", 2 * std::numbers::pi},
    {"deg", "rad", kDeg},
    {"°", "rad", kDeg},
    {"rad/s²", "rad/s²", 1},
    {"rad/s2", "rad/s²", 1},
    {"N·m", "N·m", 1},
    {"Nm", "N·m", 1},
    {"N*m", "N·m", 1},
    {"kg·m²", "kg·m²", 1},
    {"kgm2", "kg·m²", 1},
    {"kg*m^2", "kg·m²", 1},
    {"N·m·s/rad", "N·m·s/rad", 1},
    {"Nms/rad", "N·m·s/rad", 1},
    {"N*m*s/rad", "N·m·s/rad", 1},
    {"N·m/rad", "N·m/rad", 1},
    {"Nm/rad", "N·m/rad", 1},
    {"kg", "kg", 1},
    {"g", "kg", 1e-3},
    {"m", "m", 1},
    {"mm", "m", 1e-3},
    {"µm", "m", 1e-6},
    {"um", "m", 1e-6},
    {"m/s", "m/s", 1},
    {"m/min", "m/s", 1.0 / 60},
    {"mm/s", "m/s", 1e-3},
    {"mm/min", "m/s", 1e-3 / 60},
    {"N", "N", 1},
    {"kN", "N", 1e3},
    // A rate, such as a position controller's gain Kv; not Hz, so a gain in 1/s is not taken for a
    // frequency (ω = 2π·f would be off by 2π).
    {"1/s", "1/s", 1},
    {"m/s²", "m/s²", 1},
    {"m/s2", "m/s²", 1},
    {"Hz", "Hz", 1},
    {"%", "%", 1},
    {"A", "A", 1},
    {"mA", "A", 1e-3},
    {"V", "V", 1},
    {"mV", "V", 1e-3},
    {"W", "W", 1},
    {"kW", "W", 1e3},
}};

const UnitDef* find_unit(std::string_view u) {
  for (const auto& d : kUnits)
    if (d.name == u) return &d;
  return nullptr;
}

}  // namespace

bool is_known_unit(std::string_view unit) { return find_unit(unit) != nullptr; }

std::string unknown_unit_hint(std::string_view unit) {
  std::vector<std::string_view> names;
  for (const auto& d : kUnits) names.push_back(d.name);
  if (std::string hint = did_you_mean(unit, names); !hint.empty()) return hint;
  std::string all;
  for (const auto& d : kUnits) all += (all.empty() ? "" : ", ") + std::string(d.name);
  return "the units there are: " + all;
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::optional<Quantity> parse_quantity(std::string_view text, std::string* why) {
  const std::string_view s = trim(text);
  if (s.empty()) {
    *why = "empty value; write a number, e.g. 0.5 or 21ms";
    return std::nullopt;
  }
  const char* first = s.data();
  const char* last = s.data() + s.size();
  if (*first == '+') ++first;  // from_chars takes no leading '+'
  double v = 0;
  const auto [end, ec] = std::from_chars(first, last, v, std::chars_format::general);
  if (ec == std::errc::result_out_of_range) {
    *why = fmt::format("'{}' is out of range of a 64-bit float", s);
    return std::nullopt;
  }
  if (ec != std::errc() || end == first) {
    *why = fmt::format("'{}' is not a number; write e.g. 0.5, -3, 1e-4 or 21ms", s);
    return std::nullopt;
  }
  if (!std::isfinite(v)) {
    *why = fmt::format("'{}' is not a finite number", s);
    return std::nullopt;
  }
  // "nan"/"inf" parse as numbers in from_chars' general format; they end up here too.
  Quantity q{v, trim(std::string_view(end, static_cast<std::size_t>(last - end)))};
  if (!q.unit.empty() && (q.unit.front() == 'x' || q.unit.front() == 'X') && v == 0 && end - first == 1) {
    *why = fmt::format("'{}': numbers are decimal here; write {} in decimal", s, s);
    return std::nullopt;
  }
  // A unit that starts with a digit (1/min) stands apart from the number: "1200 1/min".
  const bool apart = end < last && (*end == ' ' || *end == '\t');
  if (!q.unit.empty() && std::isdigit(static_cast<unsigned char>(q.unit.front())) && apart && find_unit(q.unit))
    return q;
  if (!q.unit.empty() && q.unit.front() == '/' && end[-1] == '1' && find_unit("1" + std::string(q.unit))) {
    const std::string_view number(first, static_cast<std::size_t>(end - 1 - first));
    *why = number.empty() ? fmt::format("'{}' has no number; write e.g. '60 1{}'", s, q.unit)
                          : fmt::format("'{}': write the number and the unit apart, '{} 1{}', or in rpm", s, number,
                                        q.unit);
    return std::nullopt;
  }
  if (!q.unit.empty() && std::string_view("0123456789.+-eE").find(q.unit.front()) != std::string_view::npos) {
    *why = fmt::format("'{}' is not a number; write e.g. 0.5, -3, 1e-4 or 21ms", s);
    return std::nullopt;
  }
  return q;
}

std::optional<double> convert_to(const Quantity& q, std::string_view target, std::string* why) {
  if (q.unit.empty() || q.unit == target) return q.value;
  const UnitDef* from = find_unit(q.unit);
  if (!from) {
    *why = fmt::format("unknown unit '{}'", q.unit);
    return std::nullopt;
  }
  if (target.empty()) {
    *why = fmt::format("unit '{}' given for a value without unit; write a plain number", q.unit);
    return std::nullopt;
  }
  const UnitDef* to = find_unit(target);
  if (!to || to->si != from->si) {
    *why = fmt::format("unit '{}' does not measure the same as '{}'; write the value in {}", q.unit, target, target);
    return std::nullopt;
  }
  return q.value * from->factor / to->factor;
}

std::optional<std::string> unit_times_second(std::string_view unit) {
  if (unit == "1/s") return std::string();
  for (std::string_view per : {"/s", "/s²", "/s2"})
    if (unit.size() > per.size() && unit.substr(unit.size() - per.size()) == per) {
      std::string u(unit.substr(0, unit.size() - per.size()));
      if (per != "/s") u += "/s";
      if (is_known_unit(u)) return u;
    }
  return std::nullopt;
}

std::optional<std::string> unit_per_second(std::string_view unit) {
  if (unit.empty()) return std::nullopt;
  std::string u = std::string(unit) + "/s";
  if (unit.size() > 2 && unit.substr(unit.size() - 2) == "/s") u = std::string(unit) + "²";
  if (is_known_unit(u)) return u;
  return std::nullopt;
}

std::string_view si_unit(std::string_view unit) {
  const UnitDef* d = find_unit(unit);
  return d ? d->si : std::string_view();
}

std::optional<double> unit_factor(std::string_view from, std::string_view to) {
  const UnitDef* a = find_unit(from);
  const UnitDef* b = find_unit(to);
  if (!a || !b || a->si != b->si) return std::nullopt;
  return a->factor / b->factor;
}

namespace {

// An IEC 61131-3 based integer literal, 2#.., 8#.. or 16#.. (underscores between digits), with
// STEP 7's type prefixes B#, W#, DW# before it; nullopt, with why, if it is malformed.
std::optional<double> parse_based(std::string_view s, std::string* why) {
  const std::string_view all = s;
  for (std::string_view pre : {"DW#", "W#", "B#"})
    if (s.substr(0, pre.size()) == pre) s.remove_prefix(pre.size());
  const auto hash = s.find('#');
  int base = 0;
  if (hash == 1 && s[0] == '2') base = 2;
  if (hash == 1 && s[0] == '8') base = 8;
  if (hash == 2 && s.substr(0, 2) == "16") base = 16;
  if (base == 0) {
    *why = fmt::format("'{}' is not a number; a based literal is written 2#1010, 8#17 or 16#FF", all);
    return std::nullopt;
  }
  s.remove_prefix(hash + 1);
  double v = 0;
  bool digit_before = false;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const char ch = s[k];
    if (ch == '_' && digit_before && k + 1 < s.size() && s[k + 1] != '_') continue;
    int d = -1;
    if (ch >= '0' && ch <= '9') d = ch - '0';
    if (ch >= 'a' && ch <= 'f') d = ch - 'a' + 10;
    if (ch >= 'A' && ch <= 'F') d = ch - 'A' + 10;
    if (d < 0 || d >= base) {
      *why = fmt::format("'{}': '{}' is not a digit of base {}", all, ch, base);
      return std::nullopt;
    }
    v = v * base + d;
    digit_before = true;
    if (v > 1.8e19) break;  // beyond every type; the range check says so
  }
  if (!digit_before) {
    *why = fmt::format("'{}' has no digits after '#'", all);
    return std::nullopt;
  }
  return v;
}

}  // namespace

std::optional<double> parse_literal(std::string_view text, DataType t, std::string_view unit, std::string* why) {
  const std::string_view s = trim(text);
  if (is_integer(t) && t != DataType::BOOL && s.find('#') != std::string_view::npos) {
    const auto v = parse_based(s, why);
    if (!v) return std::nullopt;
    if (*v > type_max(t)) {
      *why = fmt::format("'{}' is outside the range of {} (0 ... {})", s, type_name(t), type_max(t));
      return std::nullopt;
    }
    return v;
  }
  if (t == DataType::BOOL) {
    if (s == "1" || s == "true" || s == "TRUE") return 1.0;
    if (s == "0" || s == "false" || s == "FALSE") return 0.0;
    *why = fmt::format("'{}' is not a BOOL; write 0, 1, true or false", s);
    return std::nullopt;
  }
  const auto q = parse_quantity(s, why);
  if (!q) return std::nullopt;
  auto v = convert_to(*q, unit, why);
  if (!v) return std::nullopt;
  if (is_integer(t) && *v != std::floor(*v)) {
    *why = fmt::format("'{}' is not a whole number, as {} needs", s, type_name(t));
    return std::nullopt;
  }
  if (*v < type_min(t) || *v > type_max(t)) {
    *why = fmt::format("'{}' is outside the range of {} ({} ... {})", s, type_name(t), type_min(t), type_max(t));
    return std::nullopt;
  }
  if (t == DataType::REAL) {
    const double held = static_cast<double>(static_cast<float>(*v));  // the value the converter holds
    if (held == 0 && *v != 0) {
      *why = fmt::format("'{}' is too small for a REAL, which would hold it as 0 (the smallest is about 1.4e-45)", s);
      return std::nullopt;
    }
    v = held;
  }
  return v;
}

std::optional<std::int64_t> parse_duration_ns(std::string_view text, std::string* why) {
  const auto q = parse_quantity(text, why);
  if (!q) return std::nullopt;
  if (q->unit.empty()) {
    *why = fmt::format("'{}' has no unit; write a time such as 1ms, 250us or 2s", trim(text));
    return std::nullopt;
  }
  const auto s = convert_to(*q, "s", why);
  if (!s) return std::nullopt;
  const double ns = *s * 1e9;
  const double whole = std::round(ns);
  // A few units in the last place absorb the unit conversion (0.1ms is 100000.00000000001 ns in
  // double); a real fraction of a nanosecond (1.0000005ms) is refused.
  if (std::abs(whole) > 9.2e18) {
    *why = fmt::format("'{}' is longer than the longest time fbchart counts (2^63 ns, about 292 years)", trim(text));
    return std::nullopt;
  }
  if (std::abs(ns - whole) > 8 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(ns))) {
    *why = fmt::format("'{}' is not a whole number of nanoseconds", trim(text));
    return std::nullopt;
  }
  return static_cast<std::int64_t>(whole);
}

std::string nearest_multiples(std::int64_t ns, std::int64_t base) {
  const std::int64_t n = ns / base;
  if (n < 1) return fmt::format("nearest: {}", format_duration(base));
  return fmt::format("nearest: {} or {}", format_duration(n * base), format_duration((n + 1) * base));
}

std::string format_duration(std::int64_t ns) {
  // The largest unit the span reaches, with as many decimals as it needs (exact: ns is whole).
  const std::int64_t a = ns < 0 ? -ns : ns;
  const auto [scale, unit] = a >= 1'000'000'000 ? std::pair{1'000'000'000LL, "s"}
                             : a >= 1'000'000   ? std::pair{1'000'000LL, "ms"}
                             : a >= 1'000       ? std::pair{1'000LL, "µs"}
                                                : std::pair{1LL, "ns"};
  std::string s = fmt::format("{}{}", ns < 0 ? "-" : "", a / scale);
  if (const std::int64_t frac = a % scale; frac != 0) {
    std::string f = fmt::format("{:0{}d}", frac, std::to_string(scale).size() - 1);
    while (f.back() == '0') f.pop_back();
    s += "." + f;
  }
  return s + " " + unit;
}

}  // namespace fbc
