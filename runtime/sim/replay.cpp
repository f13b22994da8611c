#include "runtime/io/input_file.hpp"
#include "runtime/io/csv.hpp"
#include "runtime/sim/replay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <ostream>

#include "engine/text.hpp"
#include "engine/units.hpp"
#include "runtime/io/format.hpp"
#include "runtime/io/sha256.hpp"

namespace fbc {

namespace {

// Seconds as a message says them: exact for whole nanoseconds.
std::string secs(std::int64_t ns) { return format_seconds(ns) + " s"; }

const SignalInfo* find_input(const CompiledChart& c, std::string_view name) {
  for (const SignalInfo& s : c.inputs)
    if (s.name == name) return &s;
  return nullptr;
}

}  // namespace

std::shared_ptr<const Replay> Replay::make(const CompiledChart& c, const TraceTable& t, const std::string& path,
                                           const std::string& sha256, const ReplayOptions& o,
                                           std::vector<std::string>* errors, std::vector<std::string>* warnings) {
  auto r = std::make_shared<Replay>();
  r->path_ = path;
  r->sha256_ = sha256;
  r->base_ns_ = c.base_clock_ns;
  const std::size_t errors_before = errors->size();
  const auto at = [&](int line, int column) {
    return column > 0 ? fmt::format("{}:{}:{}", path, line, column) : fmt::format("{}:{}", path, line);
  };

  // The time column: in whole nanoseconds, as the run's ticks are.
  if (t.time.size() < 2) {
    errors->push_back(fmt::format("{}: error: a recording needs at least two samples; it has {}", path, t.time.size()));
    return nullptr;
  }
  for (std::size_t k = 0; k < t.time.size(); ++k) {
    if (!(std::abs(t.time[k]) < 1e9)) {
      errors->push_back(fmt::format("{}: error: time {} s is out of range", at(t.row_lines[k], 0), t.time[k]));
      return nullptr;
    }
    r->t_ns_.push_back(std::llround(t.time[k] * 1e9));
    if (k > 0 && r->t_ns_[k] <= r->t_ns_[k - 1]) {
      errors->push_back(fmt::format("{}: error: the time does not increase (within a nanosecond): {} after {}",
                                    at(t.row_lines[k], 0), secs(r->t_ns_[k]), secs(r->t_ns_[k - 1])));
      return nullptr;
    }
  }
  const std::vector<std::int64_t>& tn = r->t_ns_;
  if (tn.front() > 0) {
    errors->push_back(
        fmt::format("{}: error: the recording starts at {}, after the run's start at 0 s; its time "
                    "must reach back to 0 (shift the time column)",
                    at(t.row_lines[0], 0), secs(tn.front())));
    return nullptr;
  }
  std::vector<std::int64_t> steps;
  steps.reserve(tn.size() - 1);
  for (std::size_t k = 1; k < tn.size(); ++k) steps.push_back(tn[k] - tn[k - 1]);
  r->end_ns_ = tn.back() + steps.back();
  if (r->end_ns_ <= 0) {
    errors->push_back(fmt::format("{}: error: the recording ends at {}, before the run's start at 0 s",
                                  at(t.row_lines.back(), 0), secs(r->end_ns_)));
    return nullptr;
  }
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  const std::int64_t median = steps[steps.size() / 2];
  const std::int64_t limit = o.max_gap_ns ? *o.max_gap_ns : median + median / 2;
  for (std::size_t k = 1; k < tn.size(); ++k)
    if (tn[k] - tn[k - 1] > limit) {
      errors->push_back(fmt::format(
          "{}: error: a gap in the recording: {} from {} (line {}) to {}, more than the {} allowed ({}; "
          "--inputs-max-gap sets it)",
          at(t.row_lines[k], 0), secs(tn[k] - tn[k - 1]), secs(tn[k - 1]), t.row_lines[k - 1], secs(tn[k]), secs(limit),
          o.max_gap_ns ? "--inputs-max-gap" : fmt::format("1.5 x its median step {}", secs(median))));
      return nullptr;
    }

  // The columns: each an interface input, in a unit that converts to the input's.
  std::vector<std::string_view> inputs;
  for (const SignalInfo& s : c.inputs) inputs.push_back(s.name);
  for (std::size_t m = 0; m < o.map.size(); ++m) {
    const auto& [input, column] = o.map[m];
    // A column drives one input, an input takes one column: a second mapping would be dropped.
    for (std::size_t e = 0; e < m; ++e) {
      if (o.map[e].second == column)
        errors->push_back(fmt::format("{}: error: --inputs-map {}={}: column '{}' is mapped to '{}' already; a column "
                                      "drives one input",
                                      path, input, column, column, o.map[e].first));
      if (o.map[e].first == input)
        errors->push_back(fmt::format("{}: error: --inputs-map {}={}: input '{}' is mapped to column '{}' already",
                                      path, input, column, input, o.map[e].second));
    }
    const bool named_input_left = column != input && find_input(c, column) &&
                                  std::none_of(o.map.begin(), o.map.end(), [&](const auto& x) { return x.first == column; });
    if (named_input_left && t.find(column) >= 0)
      warnings->push_back(fmt::format("{}: warning: --inputs-map {}={}: column '{}' now drives '{}', so input '{}' of "
                                      "the same name is not replayed from it (map it too, e.g. {}={})",
                                      path, input, column, column, input, column, column, column));
    if (!find_input(c, input)) {
      const std::string hint = did_you_mean(input, inputs);
      errors->push_back(fmt::format("{}: error: --inputs-map {}={}: '{}' is not an interface input of chart '{}'; {}",
                                    path, input, column, input, c.name,
                                    hint.empty() ? "its inputs are " + join_quoted(inputs) : hint));
    }
    if (t.find(column) < 0) {
      std::vector<std::string_view> columns(t.names.begin(), t.names.end());
      const std::string hint = did_you_mean(column, columns);
      errors->push_back(fmt::format("{}:{}: error: --inputs-map {}={}: no column '{}'; {}", path, t.header_line, input,
                                    column, column, hint.empty() ? "its columns are " + join_quoted(columns) : hint));
    }
  }
  for (std::size_t k = 0; k < t.names.size(); ++k) {
    const std::string& column = t.names[k];
    const auto mapped = std::find_if(o.map.begin(), o.map.end(), [&](const auto& m) { return m.second == column; });
    const std::string& name = mapped != o.map.end() ? mapped->first : column;
    const std::string where = at(t.header_line, t.header_columns[k]);
    const SignalInfo* in = find_input(c, name);
    if (mapped != o.map.end() && !in) continue;  // reported above
    if (!in) {
      if (c.find_signal(name)) {
        warnings->push_back(
            fmt::format("{}: warning: column '{}' is a signal of chart '{}' but not an interface "
                        "input; not replayed",
                        where, name, c.name));
        continue;
      }
      const std::string hint = did_you_mean(name, inputs);
      const std::string what = fmt::format("column '{}' is not an interface input of chart '{}'; {}", name, c.name,
                                           !hint.empty()    ? hint
                                           : inputs.empty() ? std::string("the chart has no inputs")
                                                            : fmt::format("its inputs are {}", join_quoted(inputs)));
      if (o.ignore_unknown)
        warnings->push_back(fmt::format("{}: warning: {}; ignored (--inputs-ignore-unknown)", where, what));
      else
        errors->push_back(
            fmt::format("{}: error: {} (--inputs-ignore-unknown ignores such columns with a warning)", where, what));
      continue;
    }
    if (std::any_of(r->tracks_.begin(), r->tracks_.end(), [&](const Track& tr) { return tr.input == name; })) {
      errors->push_back(fmt::format("{}: error: a second column for input '{}'", where, name));
      continue;
    }
    const std::string& unit = t.units[k];
    std::string why;
    const auto factor = convert_to(Quantity{1.0, unit}, in->unit, &why);
    if (!factor) {
      errors->push_back(fmt::format("{}: error: column '{}' is in {}, input '{}' of chart '{}' in {}: {}", where,
                                    column, unit, name, c.name, in->unit.empty() ? "no unit" : in->unit, why));
      continue;
    }
    Track tr;
    tr.input = name;
    tr.slot = in->slot;
    const DataType type = in->slot.type;
    tr.linear = o.interp == Interp::Linear && !is_integer(type);
    if (column != name) tr.note = fmt::format("column {}", column);
    const auto add_note = [&](const std::string& n) { tr.note += (tr.note.empty() ? "" : ", ") + n; };
    if (unit.empty() && !in->unit.empty())
      add_note(fmt::format("no unit in the header: taken as {}", in->unit));
    else if (unit != in->unit)
      add_note(fmt::format("from {}", unit));
    if (o.interp == Interp::Linear && !tr.linear) add_note(fmt::format("held: {}", type_name(type)));
    tr.values.reserve(tn.size());
    const std::vector<double>& col = t.columns[k];
    for (std::size_t s = 0; s < col.size(); ++s) {
      // The same unit: the values as written, bit for bit.
      const double v = unit == in->unit ? col[s] : col[s] * *factor;
      const bool whole = !is_integer(type) || v == std::floor(v);
      if (!whole || v < type_min(type) || v > type_max(type)) {
        errors->push_back(fmt::format(
            "{}: error: column '{}': {} is not a value of input '{}' ({}{})", at(t.row_lines[s], 0), column, v, name,
            type_name(type),
            is_integer(type) ? fmt::format(", a whole number in {} ... {}", type_min(type), type_max(type)) : ""));
        break;
      }
      tr.values.push_back(v);
    }
    r->tracks_.push_back(std::move(tr));
  }
  if (errors->size() > errors_before) return nullptr;
  if (r->tracks_.empty()) {
    errors->push_back(fmt::format("{}:{}: error: no column is an interface input of chart '{}'{}", path, t.header_line,
                                  c.name,
                                  inputs.empty() ? "; it has none" : "; its inputs are " + join_quoted(inputs)));
    return nullptr;
  }
  return r;
}

std::string Replay::describe() const {
  std::string s;
  for (const Track& tr : tracks_) {
    if (!s.empty()) s += ", ";
    s += tr.input + (tr.linear ? " (linear" : " (hold");
    s += tr.note.empty() ? ")" : ", " + tr.note + ")";
  }
  return s;
}

std::string Replay::provenance_line() const {
  return fmt::format("inputs: {} sha256:{} {}", path_, sha256_, describe());
}

std::vector<std::string> Replay::inputs() const {
  std::vector<std::string> v;
  for (const Track& tr : tracks_) v.push_back(tr.input);
  return v;
}

std::shared_ptr<const Replay> load_replay(const CompiledChart& c, const std::string& path, const ReplayOptions& o,
                                          std::ostream& err, bool* io_failure) {
  *io_failure = false;
  std::string read_why;
  const auto text = read_input_file(path, kMaxTraceBytes, "recording", &read_why);
  if (!text) {
    err << fmt::format("error: recording: {}\n", read_why);
    *io_failure = true;
    return nullptr;
  }
  std::string why;
  const auto table = read_trace_csv(*text, path, &why);
  if (!table) {
    err << error_line(why, path) << '\n';
    return nullptr;
  }
  std::vector<std::string> errors, warnings;
  auto r = Replay::make(c, *table, path, sha256_hex(*text), o, &errors, &warnings);
  for (const auto& w : warnings) err << w << '\n';
  for (const auto& e : errors) err << e << '\n';
  return r;
}

std::int64_t replay_duration_ns(const std::vector<std::shared_ptr<const Replay>>& r, std::int64_t base_ns) {
  std::int64_t end = r.front()->end_ns();
  for (const auto& x : r) end = std::min(end, x->end_ns());
  // The last tick at (ticks − 1)·base must be before the end.
  return std::max<std::int64_t>(0, (end + base_ns - 1) / base_ns) * base_ns;
}

std::string check_replay_covers(const std::vector<std::shared_ptr<const Replay>>& r, std::int64_t ticks,
                                std::int64_t base_ns) {
  const std::int64_t last = (ticks - 1) * base_ns;
  for (const auto& x : r)
    if (last >= x->end_ns())
      return fmt::format(
          "the run lasts {}, longer than the recording {} covers: {} ... {} (its last sample at {} held for one "
          "step); run at most {} with --duration",
          format_duration(ticks * base_ns), x->path(), secs(x->start_ns()), secs(x->end_ns()),
          secs(x->last_sample_ns()), format_duration(replay_duration_ns({x}, base_ns)));
  return {};
}

}  // namespace fbc
