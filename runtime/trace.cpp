#include "runtime/trace.hpp"

#include <fmt/format.h>

namespace fbc {

Trace::Trace(std::vector<SignalInfo> signals, std::int64_t sample_ticks, std::size_t max_rows)
    : signals_(std::move(signals)), sample_ticks_(sample_ticks), max_rows_(max_rows) {
  for (const SignalInfo& s : signals_) slots_.push_back(s.slot);
  ticks_.reserve(max_rows_);
  values_.reserve(max_rows_ * signals_.size());
}

std::string format_seconds(std::int64_t ns) {
  const bool neg = ns < 0;
  const std::uint64_t a = neg ? static_cast<std::uint64_t>(-ns) : static_cast<std::uint64_t>(ns);
  std::string s = fmt::format("{}{}", neg ? "-" : "", a / 1'000'000'000);
  std::uint64_t frac = a % 1'000'000'000;
  if (frac == 0) return s;
  std::string f = fmt::format("{:09d}", frac);
  while (f.back() == '0') f.pop_back();
  return s + "." + f;
}

std::string format_value(double v, DataType t) {
  switch (t) {
    case DataType::BOOL:
    case DataType::INT:
    case DataType::DINT: return fmt::format("{}", static_cast<std::int64_t>(v));
    case DataType::REAL: return fmt::format("{}", static_cast<float>(v));
    case DataType::LREAL: return fmt::format("{}", v);
  }
  return {};
}

std::string Trace::csv(std::int64_t base_clock_ns) const {
  std::string out = "time [s]";
  for (const SignalInfo& s : signals_) {
    out += ',';
    out += s.name;
    if (!s.unit.empty()) out += fmt::format(" [{}]", s.unit);
  }
  out += '\n';
  for (std::size_t r = 0; r < rows_; ++r) {
    out += format_seconds(ticks_[r] * base_clock_ns);
    for (std::size_t c = 0; c < signals_.size(); ++c) {
      out += ',';
      out += format_value(value(r, c), signals_[c].slot.type);
    }
    out += '\n';
  }
  return out;
}

}  // namespace fbc
