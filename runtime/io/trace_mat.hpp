// A trace as a MATLAB v5 MAT-file (libmatio), for `--format mat`: the same
// signals, units and provenance as trace.csv, laid out so that
// load('trace.mat') then plot(time, omega_r) works. The variables:
//   time        N×1 double, s (the same doubles as the CSV's time column)
//   <signal>    N×1 double per signal, named as mat_variable_names() says
//   signals     M×1 cell of char: the signals' own names ("dyn.limit.QU")
//   variables   M×1 cell of char: the variable holding each of them
//   units       M×1 cell of char: each signal's unit, '' for none (UTF-8 text as UTF-16 chars)
//   provenance  1×K char: the CSV's '#' lines without the '# ', one per line
// Every value is the double the run held: a REAL's float widened exactly, an
// integer or BOOL as a whole number.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/io/trace.hpp"

namespace fbc {

class OutputSet;

// MATLAB's limit on one variable of a v5 file (2^31 - 1 bytes), and so the
// rows a trace.mat can hold: one column of doubles with its headers within it.
inline constexpr std::int64_t kMatVariableBytes = 2'147'483'647;
inline constexpr std::int64_t kMatMaxRows = (kMatVariableBytes - 120) / 8;

// MATLAB variable names for trace signals, in order: every character that is
// not a letter, digit or '_' becomes '_' ("dyn.limit.QU" -> dyn_limit_QU), a
// name that does not start with a letter gets an 'x' before it, at most 63
// characters; a name already taken (by an earlier signal, one of the file's
// own variables above, or a MATLAB keyword) gets the first free "_2", "_3"...
std::vector<std::string> mat_variable_names(const std::vector<std::string>& signals);

struct MatColumn {
  std::string name, unit;  // the signal's own name and unit
  const double* values;    // `rows` of them
};

struct MatTrace {
  std::size_t rows = 0;
  const double* time = nullptr;  // s
  std::vector<MatColumn> columns;
  std::string provenance;
};

// The time of a row, s: the nearest double to the exact decimal a CSV trace
// writes (one correctly rounded division), so the two hold the same time.
inline double trace_seconds(std::int64_t ns) { return static_cast<double>(ns) / 1e9; }

// Writes `t` to `path` (a new file of the caller's, in a folder only it can
// write) as an uncompressed MAT v5 file. On failure says why (without the path).
bool write_trace_mat(const std::string& path, const MatTrace& t, std::string* why);

// Stages `t` in `set` as `name` (write_trace_mat); says why not, naming the file.
bool add_trace_mat(OutputSet& set, const std::string& name, const MatTrace& t, std::string* why);

// A trace's rows taken as columns into a scratch file (each column has room
// for every row the run may take), so that its memory does not grow with the
// run; write() maps that file and writes the MAT-file from it.
class TraceMatColumns : public TraceSink {
 public:
  // `fd`: the scratch file, open for reading and writing; `rows`: the most the run takes.
  TraceMatColumns(int fd, std::vector<SignalInfo> signals, std::int64_t base_clock_ns, std::size_t rows);
  void take(const std::int64_t* ticks, const double* values, std::size_t n) override;
  // The rows taken, staged as `name` (add_trace_mat); the first error writing the scratch file fails it.
  bool write(OutputSet& set, const std::string& name, const std::string& provenance, std::string* why) const;

 private:
  void put(std::size_t column, std::size_t n);  // column_'s n values at row taken_ of `column`
  int fd_;
  std::vector<SignalInfo> signals_;
  std::int64_t base_clock_ns_;
  std::size_t capacity_, taken_ = 0;
  std::vector<double> column_;  // one chunk of one column
  int error_ = 0;               // errno of the first failed write
};

}  // namespace fbc
