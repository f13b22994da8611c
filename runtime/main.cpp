// fbchart: check, run and document DCC-style function-block charts.
#include <iostream>

#include <CLI/CLI.hpp>

#include "runtime/commands.hpp"
#include "runtime/version.hpp"

namespace {

void add_chart_options(CLI::App* cmd, fbc::ChartArgs& a) {
  cmd->add_option("chart", a.chart, "chart XML file")->required();
  cmd->add_option("--set", a.set, "override a parameter: NAME=VALUE (units allowed: 21ms, 1200rpm)");
  cmd->add_flag("--strict", a.strict, "treat warnings (feedback loops) as errors");
  cmd->add_flag("--dataflow", a.dataflow, "order every runtime group by data flow instead of the chart's order");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"fbchart: DCC-style function-block charts, checked, compiled and simulated"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(fbc::version()));

  fbc::ChartArgs check;
  auto* c = app.add_subcommand("check", "check a chart: every error at once, or a summary");
  add_chart_options(c, check);

  fbc::RunArgs run;
  auto* r = app.add_subcommand("run", "simulate a chart and write a CSV trace");
  add_chart_options(r, run.chart);
  r->add_option("--duration", run.duration, "simulated time, e.g. 2s or 500ms")->capture_default_str();
  r->add_option("--trace", run.trace, "signals to trace: block.PIN, interface or parameter names, comma-separated");
  r->add_option("--sample", run.sample, "trace sampling time (default: the fastest runtime group's)");
  r->add_option("--out", run.out, "output folder")->capture_default_str();
  r->add_flag("--force", run.force, "overwrite existing results in the output folder");

  std::string block_type;
  bool markdown = false;
  auto* b = app.add_subcommand("blocks", "list block types, or describe one");
  b->add_option("type", block_type, "block type, e.g. PIC");
  b->add_flag("--markdown", markdown, "the whole block reference as Markdown (docs/blocks.md)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : fbc::kExitInvalid;
  }
  if (c->parsed()) return fbc::cmd_check(check, std::cout, std::cerr);
  if (r->parsed()) return fbc::cmd_run(run, std::cout, std::cerr);
  if (b->parsed()) return fbc::cmd_blocks(block_type, markdown, std::cout, std::cerr);
  return fbc::kExitInvalid;
}
