// Signal traces of a run. Rows are taken into memory reserved up front (the
// cyclic path allocates nothing). Either all rows are kept (small runs, tests),
// or they are handed in chunks to sinks (the CSV file, the plot's copy) as the
// run goes, so a trace's memory does not grow with the run's duration.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "engine/compiled_chart.hpp"
#include "engine/context.hpp"

namespace fbc {

// Takes a trace's rows as they come, in order.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  // `n` rows: their tick indices, and their values row after row (one per signal).
  virtual void take(const std::int64_t* ticks, const double* values, std::size_t n) = 0;
};

class Trace {
 public:
  // Samples `signals` after every tick whose index is a multiple of sample_ticks, for up to
  // max_rows rows, all kept in memory.
  Trace(std::vector<SignalInfo> signals, std::int64_t sample_ticks, std::size_t max_rows);
  // The same, handing the rows to `sinks` every `chunk_rows` rows and at finish(); only the
  // rows of one chunk are held.
  Trace(std::vector<SignalInfo> signals, std::int64_t sample_ticks, std::size_t max_rows,
        std::vector<TraceSink*> sinks, std::size_t chunk_rows = 4096);

  // Call after Context::step(); records a row when the executed tick is due.
  void after_step(const Context& ctx) {
    const std::int64_t k = ctx.tick() - 1;
    if (k < next_ || rows_ == max_rows_) return;  // a comparison a tick, the division only at a row
    next_ = (k / sample_ticks_ + 1) * sample_ticks_;
    if (held_ == chunk_) flush();
    ticks_[held_] = k;
    double* row = &values_[held_ * slots_.size()];
    for (std::size_t c = 0; c < slots_.size(); ++c) row[c] = ctx.read(slots_[c]);
    ++held_;
    ++rows_;
  }
  // The tick whose step records the next row; none (INT64_MAX) once max_rows are recorded.
  std::int64_t next_row_tick() const {
    return rows_ == max_rows_ ? std::numeric_limits<std::int64_t>::max() : next_;
  }
  // Hands the rows still held to the sinks (streaming only).
  void finish();

  std::size_t rows() const { return rows_; }
  const std::vector<SignalInfo>& signals() const { return signals_; }
  // Of the rows kept (all of them, unless streaming).
  double value(std::size_t row, std::size_t col) const { return values_[row * signals_.size() + col]; }
  std::int64_t tick(std::size_t row) const { return ticks_[row]; }

  // The column names: "time [s]" then "name [unit]" per signal, and a newline.
  std::string csv_header() const;
  // CSV text of the rows kept: the header, one line per row.
  std::string csv(std::int64_t base_clock_ns) const;

 private:
  void flush();
  std::vector<SignalInfo> signals_;
  std::vector<Slot> slots_;  // of signals_, what the cyclic path reads
  std::int64_t sample_ticks_;
  std::size_t max_rows_, chunk_;
  std::vector<TraceSink*> sinks_;
  std::int64_t next_ = 0;  // the tick index of the next row
  std::size_t rows_ = 0, held_ = 0;
  std::vector<std::int64_t> ticks_;
  std::vector<double> values_;
};

// Appends CSV lines for `n` rows (time in s, then each value as its type is written).
void append_csv_rows(std::string& out, const std::vector<SignalInfo>& signals, std::int64_t base_clock_ns,
                     const std::int64_t* ticks, const double* values, std::size_t n);

}  // namespace fbc
