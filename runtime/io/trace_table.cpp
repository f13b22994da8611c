#include "runtime/io/trace_table.hpp"

#include <cmath>

#include <cctype>

#include <fmt/format.h>

#include "engine/units.hpp"
#include "runtime/io/csv.hpp"

namespace fbc {

int TraceTable::find(std::string_view name) const {
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return static_cast<int>(k);
  return -1;
}

std::vector<double> TraceTable::column_in(const std::string& name, std::string_view unit) const {
  if (name.empty()) return {};
  const int c = find(name);
  if (c < 0) return {};
  std::vector<double> v = columns[static_cast<std::size_t>(c)];
  const std::string& from = units[static_cast<std::size_t>(c)];
  if (!unit.empty() && !from.empty() && from != unit) {
    std::string why;
    if (const auto factor = convert_to(Quantity{1.0, from}, unit, &why))
      for (double& x : v) x *= *factor;
  }
  return v;
}

TraceTable to_table(const Trace& t, std::int64_t base_clock_ns) {
  TraceTable tt;
  for (const SignalInfo& s : t.signals()) {
    tt.names.push_back(s.name);
    tt.units.push_back(s.unit);
  }
  tt.columns.assign(t.signals().size(), {});
  for (auto& c : tt.columns) c.reserve(t.rows());
  tt.time.reserve(t.rows());
  for (std::size_t r = 0; r < t.rows(); ++r) {
    tt.time.push_back(static_cast<double>(t.tick(r) * base_clock_ns) * 1e-9);
    for (std::size_t c = 0; c < t.signals().size(); ++c) tt.columns[c].push_back(t.value(r, c));
  }
  return tt;
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// "n_r [rpm]" -> n_r, rpm; "n_r" -> n_r, "".
std::pair<std::string_view, std::string_view> name_and_unit(std::string_view f) {
  f = trim(f);
  const auto open = f.rfind(" [");
  if (open == std::string_view::npos || !f.ends_with(']')) return {f, {}};
  return {trim(f.substr(0, open)), trim(f.substr(open + 2, f.size() - open - 3))};
}

bool is_time_name(std::string_view n) {
  std::string lower(n);
  for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return lower == "time" || lower == "t" || lower == "zeit";
}

}  // namespace

std::optional<TraceTable> read_trace_csv(const std::string& text, const std::string& path, std::string* why) {
  // A run's trace.mat where a CSV is read (plot, compare, --inputs): said as such, not as a line that is no number.
  if (text.rfind("MATLAB 5.0 MAT-file", 0) == 0) {
    *why = fmt::format("{}: a MATLAB MAT-file; fbchart reads traces as CSV: run with --format csv,mat to have the "
                       "trace.csv beside it",
                       path);
    return std::nullopt;
  }
  TraceTable t;
  double time_factor = 1;  // the time column's unit to s
  const auto on_comment = [&](std::string_view c) { t.comments.emplace_back(c); };
  const auto on_row = [&](const CsvRow& row, bool header) -> std::string {
    const auto& fields = row.fields;
    if (header) {
      const auto [time, unit] = name_and_unit(fields[0]);
      if (!is_time_name(time))
        return fmt::format("{}:{}:{}: the first column must be the time, e.g. 'time [s]' or 'Time [ms]'; the "
                           "header starts with '{}'",
                           path, row.line, row.columns[0], fields[0]);
      std::string unit_why;
      const auto factor = unit.empty() ? std::nullopt : convert_to(Quantity{1.0, unit}, "s", &unit_why);
      if (!factor)
        return fmt::format("{}:{}:{}: the time column '{}' needs a unit of time, e.g. '{} [s]' or '{} [ms]'{}", path,
                           row.line, row.columns[0], fields[0], time, time,
                           unit.empty() ? "" : fmt::format(" ({})", unit_why));
      time_factor = *factor;
      t.header_line = row.line;
      for (std::size_t k = 1; k < fields.size(); ++k) {
        const auto [name, u] = name_and_unit(fields[k]);
        t.names.emplace_back(name);
        t.units.emplace_back(u);
        t.header_columns.push_back(row.columns[k]);
      }
      t.columns.assign(t.names.size(), {});
      return {};
    }
    double v = 0;
    for (std::size_t k = 0; k < fields.size(); ++k) {
      if (!csv_number(fields[k], row.separator, &v))
        return fmt::format("{}:{}:{}: field {} ('{}') '{}' is not a number", path, row.line, row.columns[k], k + 1,
                           k == 0 ? "time" : t.names[k - 1], fields[k]);
      // Beyond this, a difference of two values (an axis span, an error) overflows a double.
      if (std::abs(v) > kMaxTraceMagnitude)
        return fmt::format("{}:{}:{}: field {} ('{}') {} is beyond ±{:g}, more than any signal of a chart reaches "
                           "and more than a plot or a comparison can take the difference of",
                           path, row.line, row.columns[k], k + 1, k == 0 ? "time" : t.names[k - 1], fields[k],
                           kMaxTraceMagnitude);
      if (k == 0) {
        v *= time_factor;
        if (!t.time.empty() && !(v > t.time.back()))
          return fmt::format("{}:{}:{}: the time does not increase: {} s after {} s on line {}", path, row.line,
                             row.columns[0], v, t.time.back(), t.row_lines.back());
        t.time.push_back(v);
        t.row_lines.push_back(row.line);
      } else {
        t.columns[k - 1].push_back(v);
      }
    }
    return {};
  };
  *why = read_csv(text, path, on_comment, on_row);
  if (!why->empty()) return std::nullopt;
  return t;
}

}  // namespace fbc
