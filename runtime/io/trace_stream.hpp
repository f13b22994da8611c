// Where a streamed trace's rows go while the run goes: CSV lines into a file,
// and a copy for the plot whose size does not grow with the run.
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/io/trace.hpp"
#include "runtime/io/trace_table.hpp"

namespace fbc {

// Appends each chunk of rows to `file` as CSV lines; the first write error is kept and ends the writing.
class TraceCsvWriter : public TraceSink {
 public:
  TraceCsvWriter(std::FILE* file, std::vector<SignalInfo> signals, std::int64_t base_clock_ns)
      : file_(file), signals_(std::move(signals)), base_clock_ns_(base_clock_ns) {}
  void take(const std::int64_t* ticks, const double* values, std::size_t n) override;
  bool ok() const { return error_ == 0; }
  int error() const { return error_; }  // errno of the failed write

 private:
  std::FILE* file_;
  std::vector<SignalInfo> signals_;
  std::int64_t base_clock_ns_;
  std::string text_;  // one chunk's lines; its capacity is kept from chunk to chunk
  int error_ = 0;
};

// The rows a plot needs. While the run's rows hold at most kAllValues values,
// all of them; beyond that, per signal and per time bucket, the first, lowest,
// highest and last point: what the plot draws of a pixel column, with 4096
// buckets over the run (more than a plot has pixel columns), and 4096 more
// within the detail window an experiment zooms into.
class TracePlotCopy : public TraceSink {
 public:
  static constexpr std::size_t kAllValues = 2'000'000;
  static constexpr std::size_t kBuckets = 4096;

  // `rows`: how many the run will take at most; `detail`: tick indices of the zoomed window.
  TracePlotCopy(const std::vector<SignalInfo>& signals, std::int64_t base_clock_ns, std::int64_t sample_ticks,
                std::size_t rows, std::optional<std::pair<std::int64_t, std::int64_t>> detail = std::nullopt);
  void take(const std::int64_t* ticks, const double* values, std::size_t n) override;
  bool enveloped() const { return enveloped_; }
  TraceTable table() const;

 private:
  struct Point {
    std::int64_t tick;
    double value;
  };
  struct Cell {  // one signal in one bucket
    Point first, low, high, last;
    bool used = false;
  };
  std::size_t bucket_of(std::int64_t tick) const;
  std::vector<SignalInfo> signals_;
  std::int64_t base_clock_ns_, sample_ticks_, last_tick_;
  std::optional<std::pair<std::int64_t, std::int64_t>> detail_;
  bool enveloped_;
  std::vector<std::int64_t> ticks_;  // all rows (not enveloped)
  std::vector<double> values_;
  std::vector<Cell> cells_;  // enveloped: bucket-major, one per signal
};

}  // namespace fbc
