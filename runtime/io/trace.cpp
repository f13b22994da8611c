#include "runtime/io/trace.hpp"

#include <iterator>

#include <fmt/format.h>

#include "runtime/io/format.hpp"

namespace fbc {

Trace::Trace(std::vector<SignalInfo> signals, std::int64_t sample_ticks, std::size_t max_rows)
    : Trace(std::move(signals), sample_ticks, max_rows, {}, max_rows) {}

Trace::Trace(std::vector<SignalInfo> signals, std::int64_t sample_ticks, std::size_t max_rows,
             std::vector<TraceSink*> sinks, std::size_t chunk_rows)
    : signals_(std::move(signals)),
      sample_ticks_(sample_ticks),
      max_rows_(max_rows),
      chunk_(sinks.empty() ? max_rows : std::max<std::size_t>(1, std::min(chunk_rows, max_rows))),
      sinks_(std::move(sinks)) {
  for (const SignalInfo& s : signals_) slots_.push_back(s.slot);
  ticks_.resize(chunk_);
  values_.resize(chunk_ * signals_.size());
}

void Trace::flush() {
  for (TraceSink* s : sinks_) s->take(ticks_.data(), values_.data(), held_);
  held_ = 0;
}

void Trace::finish() {
  if (!sinks_.empty() && held_ > 0) flush();
}

std::string Trace::csv_header() const {
  std::string out = "time [s]";
  for (const SignalInfo& s : signals_) {
    out += ',';
    out += s.name;
    if (!s.unit.empty()) out += fmt::format(" [{}]", s.unit);
  }
  out += '\n';
  return out;
}

std::string Trace::csv(std::int64_t base_clock_ns) const {
  std::string out = csv_header();
  append_csv_rows(out, signals_, base_clock_ns, ticks_.data(), values_.data(), held_);
  return out;
}

void append_csv_rows(std::string& out, const std::vector<SignalInfo>& signals, std::int64_t base_clock_ns,
                     const std::int64_t* ticks, const double* values, std::size_t n) {
  // Put together in a buffer on the stack, appended a block at a time: no capacity check per number.
  const std::size_t w = signals.size();
  constexpr std::size_t kRoom = kMaxNumberChars + 2;  // a number, its comma or the newline
  char buf[8192];
  char* p = buf;
  const auto room = [&] {
    if (static_cast<std::size_t>(buf + sizeof buf - p) >= kRoom) return;
    out.append(buf, static_cast<std::size_t>(p - buf));
    p = buf;
  };
  for (std::size_t r = 0; r < n; ++r) {
    room();
    p = put_seconds(p, ticks[r] * base_clock_ns);
    const double* row = values + r * w;
    for (std::size_t c = 0; c < w; ++c) {
      room();
      *p++ = ',';
      p = put_value(p, row[c], signals[c].slot.type);
    }
    *p++ = '\n';
  }
  out.append(buf, static_cast<std::size_t>(p - buf));
}

}  // namespace fbc
