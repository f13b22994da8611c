// fbchart compare: two traces of the same signals (a simulation and a drive's
// recording, or two runs): the largest and the RMS difference of each, when the
// largest is, and a plot of both and their difference.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "engine/text.hpp"
#include "engine/units.hpp"
#include "runtime/io/input_file.hpp"
#include "runtime/io/csv.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/io/manifest.hpp"
#include "runtime/io/output.hpp"
#include "runtime/io/plot.hpp"
#include "runtime/io/trace_table.hpp"
#include "runtime/sim/compare.hpp"

namespace fbc {

namespace {

struct CompareArgs {
  std::string a, b;
  std::vector<std::string> signals;    // empty: every signal both have
  std::vector<std::string> tolerance;  // VALUE or NAME=VALUE, with units
  std::string out;                     // a folder (compare.svg into it) or, ending in .svg, the file
  bool force = false;
};

// Per signal, the tolerance on max |a − b| in its unit, if one is given; nullopt after reporting a bad one.
std::optional<std::vector<std::optional<double>>> tolerances(const Comparison& c, const std::vector<std::string>& args,
                                                             std::ostream& err) {
  std::vector<std::optional<double>> tol(c.signals.size());
  for (const std::string& item : comma_list(args)) {
    const auto eq = item.find('=');
    const std::string name = eq == std::string::npos ? "" : item.substr(0, eq);
    const std::string value = eq == std::string::npos ? item : item.substr(eq + 1);
    bool found = name.empty();
    for (std::size_t k = 0; k < c.signals.size(); ++k) {
      if (!name.empty() && c.signals[k].name != name) continue;
      found = true;
      std::string why;
      const auto q = parse_quantity(value, &why);
      const auto v = q ? convert_to(*q, c.signals[k].unit, &why) : std::nullopt;
      if (!v || *v < 0) {
        err << fmt::format("error: --tolerance {}: {}\n", item, v ? "must not be negative" : why);
        return std::nullopt;
      }
      tol[k] = *v;
    }
    if (!found) {
      err << fmt::format("error: --tolerance {}: '{}' is not one of the compared signals\n", item, name);
      return std::nullopt;
    }
  }
  return tol;
}

int compare(const CompareArgs& a, std::ostream& out, std::ostream& err) {
  // -o/--out, as on every command: a folder (compare.svg and its manifest in it), or the SVG file
  // itself where the path ends in .svg.
  const bool to_file = a.out.size() > 4 && a.out.compare(a.out.size() - 4, 4, ".svg") == 0;
  const std::string out_dir = to_file ? std::string() : a.out, out_file = to_file ? a.out : std::string();
  std::optional<TraceTable> tables[2];
  for (int k = 0; k < 2; ++k) {
    const std::string& path = k ? a.b : a.a;
    std::string read_why;
    const auto text = read_input_file(path, kMaxTraceBytes, "trace", &read_why);
    if (!text) {
      err << fmt::format("error: trace: {}\n", read_why);
      return kExitInvalid;
    }
    if (const std::string w = set_mismatch(path, *text); !w.empty()) err << "warning: " << w << '\n';
    std::string why;
    tables[k] = read_trace_csv(*text, path, &why);
    if (!tables[k]) {
      err << error_line(why, path) << '\n';
      return kExitInvalid;
    }
  }
  std::vector<std::string> errors;
  const auto c = compare_traces(*tables[0], a.a, *tables[1], a.b, comma_list(a.signals), &errors);
  if (!c) {
    for (const auto& e : errors) err << "error: " << e << '\n';
    return kExitInvalid;
  }
  const auto tol = tolerances(*c, a.tolerance, err);
  if (!tol) return kExitInvalid;

  std::string plot_path = out_file;
  std::unique_ptr<OutputSet> set;
  if (!out_dir.empty()) {
    std::string why;
    if (!(set = OutputSet::open(out_dir, {"compare.manifest", {"compare.svg"}}, a.force, &why))) {
      err << "error: " << why << '\n';
      return kExitFailure;
    }
    plot_path = set->path("compare.svg");
  } else if (!plot_path.empty()) {
    std::error_code ec;
    if (!a.force && std::filesystem::exists(plot_path, ec)) {
      err << fmt::format("error: '{}' already exists; pass --force to overwrite it\n", plot_path);
      return kExitFailure;
    }
  }

  out << fmt::format("compared {} (a) with {} (b) over {} ... {} s: {} samples of a{}\n", a.a, a.b, c->times.front(),
                     c->times.back(), c->times.size(),
                     c->same_times ? ", b sampled at the same times" : "; b interpolated linearly onto a's times");
  std::vector<std::vector<std::string>> rows = {{"signal", "unit", "max |a-b|", "at [s]", "rms(a-b)", "tolerance"}};
  for (std::size_t k = 0; k < c->signals.size(); ++k) {
    const SignalDifference& d = c->signals[k];
    rows.push_back(
        {d.b_name == d.name ? d.name : d.name + "=" + d.b_name, d.unit.empty() ? "-" : d.unit,
         fmt::format("{:.6g}", d.max_abs), fmt::format("{:.6g}", d.max_at_s), fmt::format("{:.6g}", d.rms),
         (*tol)[k] ? fmt::format("{:.6g}{}", *(*tol)[k], d.max_abs > *(*tol)[k] ? " EXCEEDED" : " ok") : "-"});
  }
  std::vector<std::size_t> w(rows[0].size(), 0);
  for (const auto& r : rows)
    for (std::size_t k = 0; k < r.size(); ++k) w[k] = std::max(w[k], r[k].size());
  for (const auto& r : rows) {
    std::string line;
    for (std::size_t k = 0; k < r.size(); ++k) line += fmt::format("{}{:<{}}", k ? "  " : "", r[k], w[k]);
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << '\n';
  }

  if (!plot_path.empty()) {
    const plot::Figure fig = comparison_plot(*c, "a: " + a.a, "b: " + a.b, "compare", a.a + " − " + a.b);
    std::string why;
    const std::string svg = plot::render_svg(fig);
    if (set ? !set->add("compare.svg", svg, &why) || !set->publish(&why) : !write_file_atomic(plot_path, svg, &why, a.force)) {
      err << "error: " << why << '\n';
      return kExitFailure;
    }
    out << "plot: " << plot_path << '\n';
  }
  int code = kExitOk;
  for (std::size_t k = 0; k < c->signals.size(); ++k)
    if ((*tol)[k] && c->signals[k].max_abs > *(*tol)[k]) {
      const SignalDifference& d = c->signals[k];
      err << fmt::format("error: {}: max |a - b| {:.6g} {} (at {:.6g} s) exceeds the tolerance {:.6g} {}\n", d.name,
                         d.max_abs, d.unit, d.max_at_s, *(*tol)[k], d.unit);
      code = kExitFailure;
    }
  return code;
}

const CommandRegistration reg{
    {"compare", "compare the signals of two traces: max and RMS difference, and a plot", 26, [](Options& cmd) {
       auto a = std::make_shared<CompareArgs>();
       cmd.add_option("a", a->a, "a trace (CSV, as fbchart run writes it or a drive's export; docs/replay.md)")
           .required();
       cmd.add_option("b", a->b, "the trace to compare it with; interpolated linearly onto a's sample times")
           .required();
       cmd.add_option("--signals", a->signals,
                      "signals to compare, comma-separated (default: every one both have); NAME_A=NAME_B where the "
                      "names differ");
       cmd.add_option("--tolerance", a->tolerance,
                      "exit 1 when max |a - b| exceeds it: VALUE for every signal or NAME=VALUE, with a unit that "
                      "converts to the signal's (2rpm), comma-separated");
       cmd.add_option("-o,--out", a->out,
                      "where the plot goes: a folder (compare.svg with its manifest), or an SVG file (a path ending in .svg)");
       cmd.add_flag("--force", a->force, "overwrite an existing plot");
       return [a] { return compare(*a, std::cout, std::cerr); };
     }}};

}  // namespace
}  // namespace fbc
