// libFuzzer target: the value parsing the chart loader and the command line
// share (engine/units.hpp). Input: one byte choosing the data type and unit,
// then the text. Checks what the functions promise, not only that they return.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "engine/units.hpp"

namespace {
constexpr std::string_view kUnits[] = {"", "s", "rad/s", "N·m", "kg·m²", "rad", "%", "m", "bogus"};
constexpr fbc::DataType kTypes[] = {fbc::DataType::BOOL, fbc::DataType::INT, fbc::DataType::DINT, fbc::DataType::REAL,
                                    fbc::DataType::LREAL};

void check(bool ok) {
  if (!ok) std::abort();
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  const fbc::DataType type = kTypes[data[0] % 5];
  const std::string_view unit = kUnits[(data[0] / 5) % 9];
  std::string why;

  if (const auto q = fbc::parse_quantity(text, &why)) {
    check(std::isfinite(q->value));
    (void)fbc::convert_to(*q, unit, &why);  // may overflow to inf (1e308min in s): its callers range-check
  } else {
    check(!why.empty());
  }
  why.clear();
  if (const auto v = fbc::parse_literal(text, type, unit, &why)) {
    check(std::isfinite(*v));
    check(*v >= fbc::type_min(type) && *v <= fbc::type_max(type));
    if (fbc::is_integer(type)) check(*v == std::floor(*v));
  } else {
    check(!why.empty());
  }
  why.clear();
  if (const auto ns = fbc::parse_duration_ns(text, &why)) {
    const std::string s = fbc::format_duration(*ns);
    // What format_duration writes reads back as the same span, up to 1e15 ns (11.6 days): beyond, the
    // seconds as a double (16 digits) and their product with 1e9 can be 1 ns off.
    std::string why2;
    const auto back = fbc::parse_duration_ns(s, &why2);
    check(back.has_value());
    if (*ns > -1'000'000'000'000'000 && *ns < 1'000'000'000'000'000) check(*back == *ns);
  } else {
    check(!why.empty());
  }
  return 0;
}
