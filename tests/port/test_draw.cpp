// fbchart draw: every block with its connectors, run sequence and group; docs/deml-chart.svg is up to date.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cstdlib>
#include <regex>

#include "engine/compiler.hpp"
#include "engine/loader.hpp"
#include "runtime/port/draw.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

TEST_CASE("draw: boxes with names, types, connectors, group/sequence numbers; wires for every connection", "[port]") {
  Diagnostics d;
  const auto doc = load_chart_file(source_dir() + "/charts/experiments/ideal_bench.xml", d);
  REQUIRE(doc);
  const auto c = compile(*doc, {}, d);
  REQUIRE(c);
  const auto pc = port::make_port_chart(*c, *doc);
  const std::string svg = port::draw_svg(pc);
  CHECK(svg == port::draw_svg(pc));
  std::size_t wires = 0, boxes = 0;
  for (auto p = svg.find("class=\"w"); p != std::string::npos; p = svg.find("class=\"w", p + 1)) ++wires;
  for (auto p = svg.find("<g><rect"); p != std::string::npos; p = svg.find("<g><rect", p + 1)) ++boxes;
  CHECK(boxes == pc.blocks.size());
  std::size_t connections = 0;
  for (const auto& b : pc.blocks) {
    CHECK_THAT(svg, Catch::Contains(fmt::format("class=\"name\">{}</text>", b.dcc_name)));
    CHECK_THAT(svg, Catch::Contains(fmt::format("class=\"seq\" fill=\"", b.dcc_name)));
    CHECK_THAT(svg, Catch::Contains(fmt::format(">{}/{}</text>", pc.groups[static_cast<std::size_t>(b.group)].number, b.seq)));
    for (std::size_t k = 0; k < b.in.size(); ++k) {
      CHECK_THAT(svg, Catch::Contains(fmt::format(">{}</text>", b.type->pins[k].name)));
      const auto kind = b.in[k].kind;
      if (b.type->pins[k].dir == PinDir::In && (kind == port::Source::Kind::Block || kind == port::Source::Kind::Input))
        ++connections;
    }
  }
  for (const auto& o : pc.outputs) connections += o.from.kind == port::Source::Kind::Block;
  CHECK(wires == connections);
  CHECK_THAT(svg, Catch::Contains("runtime group 1 (125 µs)"));
  CHECK_THAT(svg, Catch::Contains("runtime group 2 (1 ms)"));
  CHECK_THAT(svg, Catch::Contains("class=\"w fb\""));  // the bench's loops, dashed
}

TEST_CASE("draw: docs/deml-chart.svg is what the command draws now", "[port]") {
  TempDir dir;
  const std::string out = dir.file("deml.svg");
  const auto r = run_fbchart("draw charts/deml/deml.xml -o " + out);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  INFO("regenerate: fbchart draw charts/deml/deml.xml -o docs/deml-chart.svg --force");
  CHECK(read_file(out) == read_file(source_dir() + "/docs/deml-chart.svg"));
  CHECK(run_fbchart("draw charts/deml/deml.xml -o " + out).exit_code == 1);  // no overwrite without --force
  if (std::system("xmllint --version >/dev/null 2>&1") == 0)
    CHECK(std::system(("xmllint --noout " + out).c_str()) == 0);
}
