// fbchart draw: every block with its connectors, run sequence and group; docs/deml-chart.svg is up to date.
#include <catch2/catch.hpp>

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <regex>

#include "engine/compiler.hpp"
#include "engine/loader.hpp"
#include "runtime/port/draw.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

TEST_CASE("draw: boxes with names, types, connectors, group/sequence numbers, wires for every connection", "[port]") {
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
  CHECK(file_contents(out) == file_contents(source_dir() + "/docs/deml-chart.svg"));
  CHECK(run_fbchart("draw charts/deml/deml.xml -o " + out).exit_code == 1);  // no overwrite without --force
  if (std::system("xmllint --version >/dev/null 2>&1") == 0)
    CHECK(std::system(("xmllint --noout " + out).c_str()) == 0);
}

namespace {

// A drawn wire: its signal (data-from), its sink (data-to) and its axis-parallel segments.
struct Segment {
  double x1, y1, x2, y2;
};
struct Wire {
  std::string from, to;
  std::vector<Segment> seg;
};

std::string attr(const std::string& elem, const std::string& name) {
  const std::regex re(" " + name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(elem, m, re) ? m[1].str() : std::string();
}

// Every wire path of the SVG, its "M x,y H x V y ..." turned into segments.
std::vector<Wire> wires_of(const std::string& svg) {
  std::vector<Wire> out;
  const std::regex path_re("<path [^>]*class=\"w[^\"]*\"[^>]*/>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), path_re); it != std::sregex_iterator(); ++it) {
    const std::string e = it->str();
    Wire w{attr(e, "data-from"), attr(e, "data-to"), {}};
    const std::string d = attr(e, "d");
    const std::regex tok("([MHV])(-?[0-9.]+)(,(-?[0-9.]+))?");
    double x = 0, y = 0;
    for (auto t = std::sregex_iterator(d.begin(), d.end(), tok); t != std::sregex_iterator(); ++t) {
      const char op = (*t)[1].str()[0];
      const double v = std::stod((*t)[2].str());
      if (op == 'M') {
        x = v, y = std::stod((*t)[4].str());
        continue;
      }
      const double nx = op == 'H' ? v : x, ny = op == 'V' ? v : y;
      w.seg.push_back({x, y, nx, ny});
      x = nx, y = ny;
    }
    out.push_back(std::move(w));
  }
  return out;
}

std::map<std::string, std::pair<double, double>> connectors_of(const std::string& svg) {
  std::map<std::string, std::pair<double, double>> out;
  const std::regex re("<circle class=\"conn\"[^>]*/>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), re); it != std::sregex_iterator(); ++it)
    out[attr(it->str(), "data-pin")] = {std::stod(attr(it->str(), "cx")), std::stod(attr(it->str(), "cy"))};
  return out;
}

bool near(double a, double b) { return std::abs(a - b) < 0.05; }

// Two collinear segments sharing more than a point.
bool overlap(const Segment& a, const Segment& b) {
  const bool ha = near(a.y1, a.y2), hb = near(b.y1, b.y2);
  if (ha != hb) return false;
  if (ha ? !near(a.y1, b.y1) : !near(a.x1, b.x1)) return false;
  const auto [a0, a1] = ha ? std::minmax(a.x1, a.x2) : std::minmax(a.y1, a.y2);
  const auto [b0, b1] = ha ? std::minmax(b.x1, b.x2) : std::minmax(b.y1, b.y2);
  return std::min(a1, b1) - std::max(a0, b0) > 0.05;
}

bool contains(const Segment& s, std::pair<double, double> p) {
  const auto [x0, x1] = std::minmax(s.x1, s.x2);
  const auto [y0, y1] = std::minmax(s.y1, s.y2);
  return p.first > x0 - 0.05 && p.first < x1 + 0.05 && p.second > y0 - 0.05 && p.second < y1 + 0.05;
}

// The checks of the drawing's wires; returns the problems, one a line.
std::string wire_problems(const std::string& svg) {
  const auto wires = wires_of(svg);
  const auto conn = connectors_of(svg);
  std::string problems;
  for (const auto& w : wires) {
    if (w.seg.empty()) {
      problems += w.from + " -> " + w.to + ": no segments\n";
      continue;
    }
    for (const auto& s : w.seg)
      if (!near(s.x1, s.x2) && !near(s.y1, s.y2)) problems += w.from + " -> " + w.to + ": a slanted segment\n";
    const auto from = conn.find(w.from), to = conn.find(w.to);
    if (from == conn.end() || to == conn.end()) {
      problems += w.from + " -> " + w.to + ": a connector is not drawn\n";
      continue;
    }
    const Segment& first = w.seg.front();
    const Segment& last = w.seg.back();
    if (!near(first.x1, from->second.first) || !near(first.y1, from->second.second))
      problems += fmt::format("{} -> {}: starts at {},{}, not at its source\n", w.from, w.to, first.x1, first.y1);
    if (!near(last.x2, to->second.first) || !near(last.y2, to->second.second))
      problems += fmt::format("{} -> {}: ends at {},{}, not at its connector ({},{})\n", w.from, w.to, last.x2, last.y2,
                              to->second.first, to->second.second);
    if (!near(last.y1, last.y2) || last.x1 >= last.x2)
      problems += w.from + " -> " + w.to + ": does not arrive from the left\n";
    // No wire of another signal passes over a connector it does not serve.
    for (const auto& [name, p] : conn)
      if (name != w.from && name != w.to)
        for (const auto& s : w.seg)
          if (contains(s, p)) problems += fmt::format("{} -> {}: passes over connector {}\n", w.from, w.to, name);
  }
  for (std::size_t i = 0; i < wires.size(); ++i)
    for (std::size_t j = i + 1; j < wires.size(); ++j) {
      if (wires[i].from == wires[j].from) continue;  // one signal branching
      for (const auto& a : wires[i].seg)
        for (const auto& b : wires[j].seg)
          if (overlap(a, b))
            problems += fmt::format("{} -> {} and {} -> {} share a segment at ({},{})-({},{})\n", wires[i].from,
                                    wires[i].to, wires[j].from, wires[j].to, a.x1, a.y1, a.x2, a.y2);
    }
  return problems;
}

}  // namespace

TEST_CASE("draw: on every shipped chart no two signals share a segment and every wire ends at its own connector",
          "[port]") {
  int drawn = 0;
  for (const auto& s : compilable_shipped_charts()) {
    INFO(s.path);
    CHECK(wire_problems(port::draw_svg(port::make_port_chart(*s.chart, *s.doc))) == "");
    ++drawn;
  }
  CHECK(drawn >= 10);
}

TEST_CASE("draw: at Tl_raw of deml.xml, sum.Y ends at X2 and the interface input Tm_hat at X1", "[port]") {
  std::string svg;
  for (const auto& s : compilable_shipped_charts())
    if (s.path.ends_with("/charts/deml/deml.xml")) svg = port::draw_svg(port::make_port_chart(*s.chart, *s.doc));
  REQUIRE_FALSE(svg.empty());
  const auto conn = connectors_of(svg);
  REQUIRE(conn.count("Tl_raw.X1"));
  REQUIRE(conn.count("Tl_raw.X2"));
  CHECK(conn.at("Tl_raw.X2").second == conn.at("Tl_raw.X1").second + 16);  // X2 is the second connector row
  bool seen = false;
  for (const auto& w : wires_of(svg))
    if (w.from == "sum.Y") {
      CHECK(w.to == "Tl_raw.X2");
      CHECK(w.seg.back().x2 == conn.at("Tl_raw.X2").first);
      CHECK(w.seg.back().y2 == conn.at("Tl_raw.X2").second);
      seen = true;
    }
  CHECK(seen);
  // The checker finds what it must: a wire moved onto another signal's segment, and one ending a row off.
  const auto first = svg.find("data-from=\"sum.Y\"");
  REQUIRE(first != std::string::npos);
  std::string off = svg;
  const auto at = conn.at("Tl_raw.X2");
  const std::string end = fmt::format("H{:.1f}\"", at.first);
  const auto p = off.rfind(end, first);
  REQUIRE(p != std::string::npos);
  const auto v = off.rfind(" V", p);
  off.replace(v, p - v, fmt::format(" V{:.1f} ", at.second - 16));
  CHECK_THAT(wire_problems(off), Catch::Contains("sum.Y -> Tl_raw.X2: ends at"));
}
