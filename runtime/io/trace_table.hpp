// A trace as columns, for summaries, plots, comparisons and replay: made from a
// run's Trace, or read back from the CSV a run wrote or a drive's trace exported
// as CSV.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/io/trace.hpp"

namespace fbc {

// The largest magnitude a trace file may hold (REAL reaches 3.4e38; LREAL beyond 1e300 is a
// diverged run, and the difference of two such values is no longer a number).
inline constexpr double kMaxTraceMagnitude = 1e300;

struct TraceTable {
  std::vector<std::string> names, units;
  std::vector<double> time;                 // s
  std::vector<std::vector<double>> columns;  // one per name
  // Set when each column has times of its own (a plot's bounded copy of a long run); `time` is then empty.
  std::vector<std::vector<double>> column_time;
  double sample_period_s = 0;  // the trace's sampling time, where `time` cannot say it
  std::vector<std::string> comments;        // the CSV's '#' lines, without the '# '
  // Where it was read from, for messages (empty when made from a Trace):
  int header_line = 0;
  std::vector<int> header_columns;  // per name: its header field's column in the line
  std::vector<int> row_lines;       // per row of `time`

  int find(std::string_view name) const;  // column index or -1
  // Column `name` converted to `unit` (e.g. rad/s to rpm); empty when the name is empty or not traced.
  std::vector<double> column_in(const std::string& name, std::string_view unit) const;
  const std::vector<double>& time_of(std::size_t column) const {
    return column_time.empty() ? time : column_time[column];
  }
  double sample_s() const { return sample_period_s > 0 ? sample_period_s : time.size() > 1 ? time[1] - time[0] : 0; }
};

TraceTable to_table(const Trace& t, std::int64_t base_clock_ns);

// Reads a trace as CSV: the one `fbchart run` writes, or a drive's trace exported
// as CSV (comma or semicolon separated, decimal comma allowed with ';', '#'
// comment lines; see docs/replay.md). The first column is the time, named
// "time", "t" or "zeit" (any case) with a unit of time in the header
// ("time [s]", "Time [ms]"), read in s; it must increase from row to row. Every
// other header field is "name [unit]" or "name". On failure returns nullopt and
// says why, starting "path:line:" (and the column where it applies); a
// trace.mat (--format mat) is named as such.
std::optional<TraceTable> read_trace_csv(const std::string& text, const std::string& path, std::string* why);

}  // namespace fbc
