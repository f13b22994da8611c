// fbchart plot: redraw plot.svg from a trace a run wrote.
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "engine/text.hpp"
#include "runtime/io/input_file.hpp"
#include "runtime/io/csv.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/sim/experiment_report.hpp"
#include "runtime/sim/simulation.hpp"
#include "runtime/io/manifest.hpp"
#include "runtime/io/output.hpp"
#include "runtime/io/plot.hpp"
#include "runtime/io/provenance.hpp"
#include "runtime/io/trace_table.hpp"

namespace fbc {

namespace {

struct PlotArgs {
  std::string trace;
  std::string out;  // empty: plot.svg beside the trace
  bool force = false;
};

int plot_trace(const PlotArgs& a, std::ostream& out, std::ostream& err) {
  std::string read_why;
  const auto text = read_input_file(a.trace, kMaxTraceBytes, "trace", &read_why);
  if (!text) {
    err << fmt::format("error: trace: {}\n", read_why);
    return kExitInvalid;
  }
  // A trace of a set that is not the one its manifest lists: say so, and leave the manifest be.
  const auto set = manifest_for(a.trace);
  const std::string wrong = set ? mismatch(*set, a.trace, *text) : std::string();
  if (!wrong.empty()) err << "warning: " << wrong << '\n';
  std::string why;
  const auto table = read_trace_csv(*text, a.trace, &why);
  if (!table) {
    err << error_line(why, a.trace) << '\n';
    return kExitInvalid;
  }
  // The run's '#' lines say what produced it and which signal plays which part.
  std::string chart, status, roles;
  for (const auto& c : table->comments) {
    if (c.rfind("chart: ", 0) == 0) chart = c.substr(7, c.find(" sha256:") - 7);
    if (c.rfind("status: ", 0) == 0) status = c.substr(8);
    if (c.rfind("roles: ", 0) == 0) roles = c.substr(7);
  }
  const std::string path =
      a.out.empty() ? (std::filesystem::path(a.trace).parent_path() / "plot.svg").string() : a.out;
  std::error_code ec;
  if (!a.force && std::filesystem::exists(path, ec)) {
    err << fmt::format("error: '{}' already exists; pass --force to overwrite it, or name another with -o\n", path);
    return kExitFailure;
  }
  const std::string title = chart.empty() ? a.trace : chart;
  const std::string subtitle = fmt::format("{}{}", a.trace, status.rfind("incomplete", 0) == 0 ? " · INCOMPLETE: " + status : "");
  const plot::Figure fig = roles.empty() ? trace_plot(*table, title, subtitle)
                                         : experiment_plot(parse_roles_line(roles), *table, title, subtitle);
  const std::string svg = with_metadata(plot::render_svg(fig), comment_head(table->comments));
  // Redrawn as the plot.svg of a run's whole set, beside its trace, the plot is of that set: it
  // joins the set's manifest, unless another run published there meanwhile. A plot under another
  // name is the user's file, not the run's.
  const auto folder = [](const std::string& p) {
    const auto d = std::filesystem::path(p).parent_path();
    return d.empty() ? std::filesystem::path(".") : d;
  };
  const std::string plot_name = std::filesystem::path(path).filename().string();
  std::error_code ec2;
  const bool set_plot = set && std::filesystem::path(set->path).filename() == run_output_family().manifest &&
                        plot_name == "plot.svg" && std::filesystem::equivalent(folder(path), folder(set->path), ec2);
  const bool in_set = set_plot && wrong.empty();
  if (set_plot && !wrong.empty()) {
    // The set's own plot.svg, drawn from a trace the manifest does not list: writing it would leave the
    // set neither the old one nor a new one.
    err << fmt::format("error: {}: nothing written, as the trace is not the one {} lists and {} belongs to that set; "
                       "name another file with -o\n",
                       path, set->path, plot_name);
    return kExitFailure;
  }
  if (!(in_set ? write_into_set(*set, std::filesystem::path(a.trace).filename().string(), plot_name, svg, a.force, &why)
               : write_file_atomic(path, svg, &why, a.force))) {
    err << "error: " << why << '\n';
    return kExitFailure;
  }
  out << fmt::format("plot: {} ({} signal(s), {} rows{}{})\n", path, table->names.size(), table->time.size(),
                     roles.empty() ? "" : ", experiment panels", in_set ? ", in " + set->path : "");
  return kExitOk;
}

const CommandRegistration reg{{"plot", "redraw the plot of a trace.csv a run wrote", 25, [](Options& cmd) {
                                 auto a = std::make_shared<PlotArgs>();
                                 cmd.add_option("trace", a->trace, "trace.csv written by fbchart run").required();
                                 cmd.add_option("-o,--out", a->out, "SVG file (default: plot.svg beside the trace)");
                                 cmd.add_flag("--force", a->force, "overwrite an existing plot");
                                 return [a] { return plot_trace(*a, std::cout, std::cerr); };
                               }}};

}  // namespace
}  // namespace fbc
