#include "runtime/io/format.hpp"

#include <fmt/compile.h>
#include <fmt/format.h>

#include "engine/units.hpp"

namespace fbc {

void append_seconds(std::string& out, std::int64_t ns) {
  const bool neg = ns < 0;
  const std::uint64_t a = neg ? static_cast<std::uint64_t>(-ns) : static_cast<std::uint64_t>(ns);
  if (neg) out += '-';
  const fmt::format_int whole(a / 1'000'000'000);
  out.append(whole.data(), whole.size());
  std::uint64_t frac = a % 1'000'000'000;
  if (frac == 0) return;
  // Nine decimals less the trailing zeros: 125 µs is "0.000125", the fraction 125 after three leading zeros.
  int digits = 9;
  while (frac % 10 == 0) {
    frac /= 10;
    --digits;
  }
  const fmt::format_int f(frac);
  out += '.';
  out.append(static_cast<std::size_t>(digits) - f.size(), '0');
  out.append(f.data(), f.size());
}

void append_value(std::string& out, double v, DataType t) {
  switch (t) {
    case DataType::BOOL:
    case DataType::INT:
    case DataType::DINT: {
      const fmt::format_int i(static_cast<std::int64_t>(v));
      out.append(i.data(), i.size());
      return;
    }
    // Compiled formats into a buffer on the stack: the same text as "{}", without parsing the
    // format at every value (a trace writes millions; issue 19's 0.1 µs a row).
    case DataType::REAL: {
      char buf[32];
      out.append(buf, static_cast<std::size_t>(fmt::format_to(buf, FMT_COMPILE("{}"), static_cast<float>(v)) - buf));
      return;
    }
    case DataType::LREAL: {
      char buf[32];
      out.append(buf, static_cast<std::size_t>(fmt::format_to(buf, FMT_COMPILE("{}"), v) - buf));
      return;
    }
  }
}

std::string format_seconds(std::int64_t ns) {
  std::string s;
  append_seconds(s, ns);
  return s;
}

std::string format_value(double v, DataType t) {
  std::string s;
  append_value(s, v, t);
  return s;
}

std::string group_label(const CompiledGroup& g) {
  return fmt::format("group {} ({})", g.number, format_duration(g.sampling_ns));
}

}  // namespace fbc
