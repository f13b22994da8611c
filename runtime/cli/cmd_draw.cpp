// fbchart draw chart.xml -o chart.svg: the chart as a block diagram.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "engine/loader.hpp"
#include "runtime/cli/chart_args.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/cli/emit.hpp"
#include "runtime/port/draw.hpp"

namespace fbc {

namespace {

struct DrawArgs {
  ChartArgs chart;
  std::string out;
  bool force = false;
};

int draw(const DrawArgs& a, std::ostream& out, std::ostream& err) {
  const auto c = build_chart(a.chart, err);
  if (!c) return kExitInvalid;
  Diagnostics d;  // compiled just now, so it loads
  const auto doc = load_chart_file(a.chart.chart, d);
  if (!doc) return kExitInvalid;
  const std::string svg = port::draw_svg(port::make_port_chart(*c, *doc));
  return port::emit(a.out, svg, a.force, fmt::format("drew chart '{}' ({} blocks) to {}", c->name, c->blocks.size(), a.out),
                    out, err);
}

const CommandRegistration reg{{"draw", "draw a chart as an SVG block diagram", 72, [](Options& cmd) {
                                 auto a = std::make_shared<DrawArgs>();
                                 add_chart_options(cmd, a->chart);
                                 cmd.add_option("-o,--out,--output", a->out, "SVG file (default: standard output)");
                                 cmd.add_flag("--force", a->force, "overwrite the output file");
                                 return [a] { return draw(*a, std::cout, std::cerr); };
                               }}};

}  // namespace
}  // namespace fbc
