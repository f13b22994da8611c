#include "runtime/io/trace_stream.hpp"

#include <algorithm>
#include <cerrno>

namespace fbc {

void TraceCsvWriter::take(const std::int64_t* ticks, const double* values, std::size_t n) {
  if (error_) return;
  text_.clear();
  append_csv_rows(text_, signals_, base_clock_ns_, ticks, values, n);
  if (std::fwrite(text_.data(), 1, text_.size(), file_) != text_.size()) error_ = errno ? errno : EIO;
}

TracePlotCopy::TracePlotCopy(const std::vector<SignalInfo>& signals, std::int64_t base_clock_ns,
                             std::int64_t sample_ticks, std::size_t rows,
                             std::optional<std::pair<std::int64_t, std::int64_t>> detail)
    : signals_(signals),
      base_clock_ns_(base_clock_ns),
      sample_ticks_(sample_ticks),
      last_tick_(static_cast<std::int64_t>(rows) * sample_ticks),
      detail_(detail),
      enveloped_(rows > kAllValues / std::max<std::size_t>(1, signals.size())) {
  if (enveloped_)
    cells_.resize((detail_ ? 2 : 1) * kBuckets * signals_.size());
  else {
    ticks_.reserve(rows);
    values_.reserve(rows * signals_.size());
  }
}

std::size_t TracePlotCopy::bucket_of(std::int64_t tick) const {
  const auto scaled = [](std::int64_t k, std::int64_t from, std::int64_t span) {
    const double b = static_cast<double>(k - from) / static_cast<double>(std::max<std::int64_t>(1, span)) * kBuckets;
    return std::min(kBuckets - 1, static_cast<std::size_t>(std::max(0.0, b)));
  };
  if (detail_ && tick >= detail_->first && tick <= detail_->second)
    return kBuckets + scaled(tick, detail_->first, detail_->second - detail_->first + 1);
  return scaled(tick, 0, last_tick_);
}

void TracePlotCopy::take(const std::int64_t* ticks, const double* values, std::size_t n) {
  const std::size_t w = signals_.size();
  if (!enveloped_) {
    ticks_.insert(ticks_.end(), ticks, ticks + n);
    values_.insert(values_.end(), values, values + n * w);
    return;
  }
  for (std::size_t r = 0; r < n; ++r) {
    Cell* cell = &cells_[bucket_of(ticks[r]) * w];
    for (std::size_t c = 0; c < w; ++c) {
      const Point p{ticks[r], values[r * w + c]};
      Cell& x = cell[c];
      if (!x.used) {
        x = {p, p, p, p, true};
        continue;
      }
      x.last = p;
      if (p.value < x.low.value) x.low = p;
      if (p.value > x.high.value) x.high = p;
    }
  }
}

TraceTable TracePlotCopy::table() const {
  TraceTable t;
  const std::size_t w = signals_.size();
  for (const SignalInfo& s : signals_) {
    t.names.push_back(s.name);
    t.units.push_back(s.unit);
  }
  t.sample_period_s = static_cast<double>(sample_ticks_ * base_clock_ns_) * 1e-9;
  const auto seconds = [&](std::int64_t tick) { return static_cast<double>(tick * base_clock_ns_) * 1e-9; };
  t.columns.assign(w, {});
  if (!enveloped_) {
    for (const std::int64_t k : ticks_) t.time.push_back(seconds(k));
    for (std::size_t c = 0; c < w; ++c) {
      t.columns[c].reserve(ticks_.size());
      for (std::size_t r = 0; r < ticks_.size(); ++r) t.columns[c].push_back(values_[r * w + c]);
    }
    return t;
  }
  // What the table can resolve: a bucket (saturation bands join across it).
  t.sample_period_s = std::max(t.sample_period_s, seconds(last_tick_) / kBuckets);
  t.column_time.assign(w, {});
  std::vector<Point> pts;
  for (std::size_t c = 0; c < w; ++c) {
    pts.clear();
    for (std::size_t b = 0; b < cells_.size() / w; ++b) {
      const Cell& x = cells_[b * w + c];
      if (x.used) pts.insert(pts.end(), {x.first, x.low, x.high, x.last});
    }
    std::sort(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.tick < b.tick; });
    pts.erase(std::unique(pts.begin(), pts.end(), [](const Point& a, const Point& b) { return a.tick == b.tick; }),
              pts.end());
    for (const Point& p : pts) {
      t.column_time[c].push_back(seconds(p.tick));
      t.columns[c].push_back(p.value);
    }
  }
  return t;
}

}  // namespace fbc
