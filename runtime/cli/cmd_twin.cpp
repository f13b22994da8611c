// fbchart twin: the DUT on the emulating dynamometer against the same DUT on
// the real load (the validation the paper's conclusion asks for).
#include <cmath>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "engine/units.hpp"
#include "runtime/cli/chart_args.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/io/output.hpp"
#include "runtime/io/plot.hpp"
#include "runtime/io/format.hpp"
#include "runtime/io/provenance.hpp"
#include "runtime/io/trace_mat.hpp"
#include "runtime/sim/simulation.hpp"

namespace fbc {

namespace {

struct TwinArgs {
  ChartArgs chart;
  std::string out = "out/twin";
  bool force = false;
  std::vector<std::string> format;  // csv, mat; empty: csv
};

int twin(const TwinArgs& a, std::ostream& out, std::ostream& err) {
  std::string bad_format;
  const auto formats = parse_trace_formats(a.format, &bad_format);
  if (!formats) {
    err << "error: " << bad_format << '\n';
    return kExitInvalid;
  }
  const auto emulated = build_chart(a.chart, err);
  if (!emulated) return kExitInvalid;
  if (!emulated->experiment || emulated->experiment->real.empty()) {
    err << fmt::format("error: {}: its <experiment> names no real counterpart; add real=\"real/{}.xml\" (the same "
                       "DUT on the real load)\n",
                       a.chart.chart, emulated->name);
    return kExitInvalid;
  }
  const ExperimentSpec& x = *emulated->experiment;
  bool real_ok = true;
  const auto real = build_real_chart(a.chart, *emulated, err, &real_ok);
  if (!real) return kExitInvalid;
  const std::string real_path = real->path;
  const std::vector<std::string> trace = {x.speed_ref + "," + x.speed_actual + "," + x.torque_dut};
  auto plan_e = plan_run(*emulated, "", "", trace, err);
  if (!plan_e) return kExitInvalid;
  plan_e->real = real;  // the figures: every tick, as fbchart run's load_error
  const auto plan_r = plan_run(*real, format_seconds(plan_e->duration_ns) + "s",
                               format_seconds(plan_e->sample_ticks * emulated->base_clock_ns) + "s", trace, err);
  if (!plan_r) return kExitInvalid;
  std::string why;
  // Within 4 GB a trace has far fewer rows than a twin.mat's columns may (kMatMaxRows); write_trace_mat checks too.
  if (!trace_fits_in_memory(*plan_e, &why) || !trace_fits_in_memory(*plan_r, &why)) {
    err << "error: " << why << '\n';
    return kExitInvalid;
  }
  const auto set = OutputSet::open(a.out, {"twin.manifest", {"twin.csv", "twin.mat", "twin_summary.csv", "twin.svg"}}, a.force,
                                   &why);
  if (!set) {
    err << "error: " << why << '\n';
    return kExitFailure;
  }
  const RunResult re = simulate(emulated, *plan_e), rr = simulate(real, *plan_r);
  for (const RunResult* r : {&re, &rr})
    if (r->fault) {
      err << "error: " << *r->fault << '\n';
      return kExitFailure;
    }
  const TraceTable te = to_table(re.trace, emulated->base_clock_ns), tr = to_table(rr.trace, real->base_clock_ns);
  const auto ne = te.column_in(x.speed_actual, "rpm"), nr = tr.column_in(x.speed_actual, "rpm");
  const auto me = te.column_in(x.torque_dut, "N·m"), mr = tr.column_in(x.torque_dut, "N·m");
  const std::size_t n = std::min({ne.size(), nr.size(), me.size(), mr.size()});
  std::string csv = "time [s],n_emulated [rpm],n_real [rpm],T_dut_emulated [N·m],T_dut_real [N·m]\n";
  for (std::size_t k = 0; k < n; ++k)
    csv += fmt::format("{},{},{},{},{}\n", format_seconds(re.trace.tick(k) * emulated->base_clock_ns), ne[k], nr[k],
                       me[k], mr[k]);
  // Computed at the base clock while the two ran (ExperimentMeter), whatever the trace's sampling.
  std::vector<SummaryFigure> figs;
  for (const auto& [from, name, doc] :
       {std::tuple{"load_error_max", "speed_difference_max", "max |n on the dynamometer − n on the real load|"},
        std::tuple{"load_error_rms", "speed_difference_rms", "RMS of that difference"},
        std::tuple{"load_torque_error_max", "torque_difference_max",
                   "max |DUT torque on the dynamometer − on the real load|"},
        std::tuple{"load_torque_error_rms", "torque_difference_rms", "RMS of that difference"}})
    if (const SummaryFigure* f = find_figure(re.figures, from)) figs.push_back({name, f->value, f->unit, doc});
  std::vector<std::string> lines = provenance(*emulated, a.chart.set);
  for (const auto& l : provenance(*real, {})) lines.push_back("real " + l);
  const std::string head = comment_head(lines);
  const std::vector<double> time(te.time.begin(), te.time.begin() + static_cast<std::ptrdiff_t>(n));
  plot::Figure fig;
  fig.title = fmt::format("{}: emulated against real", emulated->name);
  fig.subtitle = fmt::format("{} against {}", a.chart.chart, real_path);
  fig.panels.push_back({"DUT speed", "speed [rpm]",
                        {{"dynamometer", time, {ne.begin(), ne.begin() + static_cast<std::ptrdiff_t>(n)}, "#1f5fb4"},
                         {"real load", time, {nr.begin(), nr.begin() + static_cast<std::ptrdiff_t>(n)}, "#2ca02c", true}},
                        {}, {}, {}});
  fig.panels.push_back({"DUT torque", "torque [N·m]",
                        {{"dynamometer", time, {me.begin(), me.begin() + static_cast<std::ptrdiff_t>(n)}, "#1f5fb4"},
                         {"real load", time, {mr.begin(), mr.begin() + static_cast<std::ptrdiff_t>(n)}, "#2ca02c", true}},
                        {}, {}, {}});
  // The differences, what the twin is for: the figures in their titles are the base clock's, the lines the trace's.
  const auto difference_panel = [&](const char* what, const std::vector<double>& e, const std::vector<double>& r,
                                    const char* unit, const char* max_name, const char* rms_name) {
    std::vector<double> d(n);
    for (std::size_t k = 0; k < n; ++k) d[k] = e[k] - r[k];
    const SummaryFigure* mx = find_figure(figs, max_name);
    const SummaryFigure* rms = find_figure(figs, rms_name);
    std::string title = fmt::format("DUT {} difference: dynamometer − real load", what);
    if (mx && rms) title += fmt::format(" (max {:.4g} {}, RMS {:.4g} {})", mx->value, unit, rms->value, unit);
    fig.panels.push_back({title, fmt::format("{} difference [{}]", what, unit),
                          {{"dynamometer − real load", time, std::move(d), "#d62728"}}, {}, {}, {}});
  };
  difference_panel("speed", ne, nr, "rpm", "speed_difference_max", "speed_difference_rms");
  difference_panel("torque", me, mr, "N·m", "torque_difference_max", "torque_difference_rms");
  const std::string svg = with_metadata(plot::render_svg(fig), head);
  // twin.mat: the columns of twin.csv, its time as the CSV's decimals.
  std::vector<double> seconds;
  for (std::size_t k = 0; k < n; ++k) seconds.push_back(trace_seconds(re.trace.tick(k) * emulated->base_clock_ns));
  MatTrace mat{n,
               seconds.data(),
               {{"n_emulated", "rpm", ne.data()},
                {"n_real", "rpm", nr.data()},
                {"T_dut_emulated", "N·m", me.data()},
                {"T_dut_real", "N·m", mr.data()}},
               comment_text(lines)};
  if ((formats->csv && !set->add("twin.csv", head + csv, &why)) ||
      (formats->mat && !add_trace_mat(*set, "twin.mat", mat, &why)) ||
      !set->add("twin_summary.csv", head + summary_csv(figs), &why) || !set->add("twin.svg", svg, &why) ||
      !set->publish(&why)) {
    err << "error: " << why << '\n';
    return kExitFailure;
  }
  out << fmt::format("twin of '{}': the DUT on the dynamometer against the DUT on the real load ({})\n", emulated->name,
                     real_path)
      << summary_table(figs)
      << fmt::format("wrote {}/{}{}twin_summary.csv, twin.svg\n", a.out, formats->csv ? "twin.csv, " : "",
                     formats->mat ? "twin.mat, " : "");
  return kExitOk;
}

const CommandRegistration reg{{"twin", "run an experiment against the same DUT on its real load, and compare", 27,
                               [](Options& cmd) {
                                 auto a = std::make_shared<TwinArgs>();
                                 add_chart_options(cmd, a->chart);
                                 cmd.add_option("-o,--out", a->out, "output folder").capture_default_str();
                                 cmd.add_flag("--force", a->force, "overwrite existing results");
                                 cmd.add_option("--format", a->format,
                                                "file format of the two traces: csv (twin.csv, the default), mat "
                                                "(twin.mat, a MATLAB v5 file), or csv,mat for both");
                                 return [a] { return twin(*a, std::cout, std::cerr); };
                               }}};

}  // namespace
}  // namespace fbc
