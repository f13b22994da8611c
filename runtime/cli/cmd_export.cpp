// fbchart export --to port-sheet|openness|plcopen: the chart in a form to port it to DCC.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "engine/compiler.hpp"
#include "engine/loader.hpp"
#include "engine/text.hpp"
#include "runtime/cli/chart_args.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/cli/lint_args.hpp"
#include "runtime/cli/emit.hpp"
#include "runtime/fmi/fmu_export.hpp"
#include "runtime/port/lint_options.hpp"
#include "runtime/port/openness.hpp"
#include "runtime/port/openness_reader.hpp"
#include "runtime/port/plcopen.hpp"
#include "runtime/port/port_sheet.hpp"
#include "runtime/port/subchart.hpp"

namespace fbc {

namespace {

struct ExportArgs {
  ChartArgs chart;
  std::string to;
  std::string out;     // empty: stdout
  std::string format;  // port sheet: md or html (default: from -o's extension, else md)
  std::vector<std::string> bico;  // NAME=PARAM
  std::string subchart;           // export this sub-chart instance ("bench.dyn") with the chart's values
  std::string target, basic_clock;
  int hw_times = -1;
  bool force = false;
  std::vector<std::string> fmu_locals;  // --to fmu: signals shown as local variables
};

// An FMI 2.0 co-simulation FMU of the chart (docs/fmi.md): a binary archive, so only to a file.
int export_fmu(const ExportArgs& a, std::ostream& out, std::ostream& err) {
  if (a.out.empty()) {
    err << "error: --to fmu: give the FMU's file with -o (chart.fmu): it is a ZIP archive, not text\n";
    return kExitInvalid;
  }
  const auto c = build_chart(a.chart, err);
  if (!c) return kExitInvalid;
  Diagnostics d;  // compiled just now: the load succeeds, its messages were shown
  const auto doc = load_chart_file(a.chart.chart, d);
  if (!doc) return kExitInvalid;
  const std::string runtime_so = fmi::fmu_runtime_path();
  if (runtime_so.empty()) {
    err << "error: --to fmu: fbchart's FMU binary (libfbchart_fmu.so) is neither beside the fbchart binary nor in "
           "../lib/fbchart/ from it; build or install fbchart whole\n";
    return kExitInvalid;
  }
  fmi::FmuExportOptions o;
  o.locals = comma_list(a.fmu_locals);
  fmi::FmuFiles f;
  try {
    f = fmi::build_fmu(*c, *doc, runtime_so, o);
  } catch (const std::exception& e) {
    err << fmt::format("error: --to fmu: {}\n", e.what());
    return kExitInvalid;
  }
  for (const std::string& n : f.notes) err << fmt::format("note: not in the FMU: {}\n", n);
  return port::emit(a.out, fmi::zip_archive(f.files), a.force,
                    fmt::format("wrote FMU '{}' (FMI 2.0 co-simulation, GUID {}) of chart '{}' to {}",
                                f.model_identifier, f.guid, c->name, a.out),
                    out, err);
}

int export_chart(const ExportArgs& a, std::ostream& out, std::ostream& err) {
  if (a.to == "openness-reader") {
    // Not of a chart: the program that reads a drive object's DCC charts into chart files.
    if (!a.chart.chart.empty()) {
      err << fmt::format("error: --to openness-reader takes no chart ('{}'): the program it writes reads the charts "
                         "from DCC\n",
                         a.chart.chart);
      return kExitInvalid;
    }
    return port::emit(a.out, port::openness_reader_csharp(), a.force,
                      fmt::format("wrote the Openness reader to {}", a.out), out, err);
  }
  if (a.chart.chart.empty()) {
    err << fmt::format("error: --to {}: which chart? give its file\n", a.to);
    return kExitInvalid;
  }
  if (a.to == "fmu") return export_fmu(a, out, err);
  port::LintOptions lo;
  if (!lint_options(a.target, a.basic_clock, a.hw_times, lo, err)) return kExitInvalid;
  std::map<std::string, std::string> bico;
  if (!parse_bico(a.bico, bico, err)) return kExitInvalid;
  auto c = build_chart(a.chart, err);
  if (!c) return kExitInvalid;
  Diagnostics d;  // the chart compiled just now, so this load succeeds; its diagnostics are those already shown
  std::shared_ptr<const ChartDoc> doc = load_chart_file(a.chart.chart, d);
  if (!doc) return kExitInvalid;
  CompileOptions copt;
  copt.dataflow = a.chart.dataflow;
  if (!a.subchart.empty()) {
    // The sub-chart instance as a chart of its own, with every value the chart gives it.
    Diagnostics sd;
    const auto x = port::extract_subchart(*doc, *c, a.subchart, sd);
    if (x) {
      doc = x->doc;
      copt.overrides = x->overrides;
      c = compile(*doc, copt, sd);
    }
    for (const auto& m : sd.all()) err << m.str() << '\n';
    if (!x || !c) return kExitInvalid;
  }
  if (!bico_signals_known(*c, bico, err)) return kExitInvalid;
  lo.bico = bico;  // lint sees the wiring the sheet and script will have
  const port::PortChart pc = port::make_port_chart(*c, *doc, bico);

  std::string text;
  if (a.to == "port-sheet") {
    Diagnostics cd;
    const auto again = compile(*doc, copt, cd);  // the compiler's warnings are lint findings too
    port::SheetInfo info{a.chart.chart, lo, again ? port::lint_dcc(*doc, *again, cd.all(), lo) : std::vector<port::Finding>{}};
    const auto sheet = port::port_sheet(pc, info);
    std::string fmt_ = a.format;
    if (fmt_.empty()) fmt_ = std::filesystem::path(a.out).extension() == ".html" ? "html" : "md";
    if (fmt_ != "md" && fmt_ != "html") {
      err << fmt::format("error: --format {}: the port sheet is md or html\n", a.format);
      return kExitInvalid;
    }
    text = fmt_ == "html" ? sheet.html("Port sheet: " + pc.name) : sheet.markdown();
  } else if (a.to == "openness") {
    // Only what DCC runs: anything lint --dcc finds (simulation-only blocks, LREAL, sampling times DCC
    // cannot set, names it does not take ...) is refused, as is a chart the API cannot rebuild nested.
    Diagnostics cd;
    const auto again = compile(*doc, copt, cd);
    lo.nested_names = true;  // the script rebuilds sub-charts nested: each block keeps its own name
    auto findings = again ? port::lint_dcc(*doc, *again, cd.all(), lo) : std::vector<port::Finding>{};
    for (auto& r : port::openness_refusals(pc, *doc)) findings.push_back(std::move(r));
    if (again)
      for (auto& t : computing_time_findings(*again, *doc, a.target)) findings.push_back(std::move(t));
    const auto nested = port::make_nested(pc, *doc, cd);
    for (const auto& f : findings)
      if (f.rule != "feedback" && f.rule != "unread") err << f.str() << '\n';  // the compiler's, said on loading
    for (const auto& m : cd.all())
      if (m.severity == Severity::Error) err << m.str() << '\n';
    // Warnings (a BICO wire to scale) are said and do not stop the export; errors do.
    if (port::error_count(findings) > 0 || !nested) {
      err << fmt::format("{}: not exported: DCC cannot run the chart as it is, or the Openness script cannot rebuild it ({} finding(s))\n", a.chart.chart,
                         port::error_count(findings) + static_cast<std::size_t>(cd.error_count()));
      return kExitInvalid;
    }
    text = port::openness_csharp(pc, *nested, a.chart.chart + (a.subchart.empty() ? "" : " --subchart " + a.subchart), lo);
  } else if (a.to == "plcopen") {
    std::string note;
    text = port::plcopen_export(pc, doc.get(), &note);
    if (!note.empty()) err << "note: " << note << '\n';
  } else {
    err << fmt::format("error: --to {}: choose port-sheet, openness, openness-reader, plcopen or fmu\n", a.to);
    return kExitInvalid;
  }
  return port::emit(a.out, text, a.force, fmt::format("wrote {} of chart '{}' to {}", a.to, pc.name, a.out), out, err);
}

const CommandRegistration reg{
    {"export", "write a chart for porting to DCC: port sheet, Openness C#, PLCopen XML; the Openness reader", 70, [](Options& cmd) {
       auto a = std::make_shared<ExportArgs>();
       add_chart_options(cmd, a->chart);
       cmd.get_option("chart").required(false);  // openness-reader takes none; the others say so
       cmd.add_option("--to", a->to,
                      "port-sheet (Markdown or HTML), openness (C#), plcopen (TC6 XML 2.01), fmu (FMI 2.0 "
                      "co-simulation); openness-reader (C#, no chart: reads DCC charts into chart files)")
           .required();
       cmd.add_option("-o,--out,--output", a->out, "output file (default: standard output)");
       cmd.add_option("--format", a->format, "port sheet: md or html (default: from the -o extension)");
       add_bico_option(cmd, a->bico);
       cmd.add_option("--fmu-local", a->fmu_locals,
                      "--to fmu: a signal (block.PIN) the FMU shows as a local variable; repeat or comma-separate");
       cmd.add_option("--subchart", a->subchart,
                      "export this sub-chart instance (e.g. bench.dyn) as a chart of its own, with the values the "
                      "chart gives it");
       add_lint_options(cmd, a->target, a->basic_clock, a->hw_times);
       cmd.add_flag("--force", a->force, "overwrite the output file");
       return [a] { return export_chart(*a, std::cout, std::cerr); };
     }}};

}  // namespace
}  // namespace fbc
