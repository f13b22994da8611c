// fbchart export: port sheet, Openness C#, PLCopen XML (schema, round trip, identical simulation).
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <regex>
#include <set>

#include "engine/compiler.hpp"
#include "engine/context.hpp"
#include "engine/loader.hpp"
#include "runtime/port/nested.hpp"
#include "runtime/port/openness.hpp"
#include "runtime/port/plcopen.hpp"
#include "runtime/port/plcopen_iec.hpp"
#include "runtime/port/port_model.hpp"
#include "runtime/port/port_sheet.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;
namespace fs = std::filesystem;

namespace {

struct Loaded {
  std::shared_ptr<const ChartDoc> doc;
  std::shared_ptr<const CompiledChart> chart;
};

Loaded load(const std::string& path) {
  Diagnostics d;
  Loaded l;
  l.doc = load_chart_file(path, d);
  if (l.doc) l.chart = compile(*l.doc, {}, d);
  return l;
}

// Warnings allowed: "<param> 'NAME': nothing reads it" for the names given (none by default).
Loaded load_text(const std::string& xml, const std::string& path, const std::set<std::string>& may_be_unread = {}) {
  Diagnostics d;
  Loaded l;
  l.doc = load_chart_text(xml, path, d);
  INFO(diag_text(d));
  REQUIRE(l.doc);
  l.chart = compile(*l.doc, {}, d);
  REQUIRE(l.chart);
  for (const auto& w : d.all()) {
    if (w.severity != Severity::Warning) continue;
    bool allowed = false;
    for (const auto& n : may_be_unread) allowed |= w.message.rfind("<param> '" + n + "': nothing reads it", 0) == 0;
    CHECK(allowed);
  }
  return l;
}

// Every chart file under charts/ that compiles on its own (sub-charts with open inputs are skipped).
std::vector<std::string> shipped_charts() {
  std::vector<std::string> v;
  for (const auto& e : fs::recursive_directory_iterator(source_dir() + "/charts"))
    if (e.path().extension() == ".xml" && load(e.path().string()).chart) v.push_back(e.path().string());
  std::sort(v.begin(), v.end());
  return v;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (auto p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

const char* kWired = R"(<chart name="wired" baseClock="250us">
  <runtimeGroups><group number="1" sampling="1ms"/><group number="2" sampling="16ms"/></runtimeGroups>
  <parameters><param name="gain" value="2.5"/></parameters>
  <interface>
    <input name="w" unit="rad/s" bico="r0063"/>
    <output name="T" unit="N·m" from="lim.Y" bico="p1503"/>
    <output name="slow" from="avg.Y"/>
  </interface>
  <blocks>
    <block type="MUL" name="g" group="1"><pin name="X1" input="w"/><pin name="X2" param="gain"/></block>
    <block type="LIM" name="lim" group="1"><pin name="X" from="g.Y"/><pin name="LU" value="7.3"/><pin name="LL" value="-7.3"/></block>
    <block type="PT1" name="avg" group="2"><pin name="X" from="lim.Y"/><pin name="T" value="0.1s"/></block>
  </blocks>
</chart>
)";

}  // namespace

TEST_CASE("port sheet: groups, blocks in run sequence with every connector, BICO, manual steps", "[port]") {
  const auto l = load_text(kWired, "wired.xml");
  const auto pc = port::make_port_chart(*l.chart, *l.doc);
  const std::string md = port::port_sheet(pc, {"wired.xml", {}, {}}).markdown();
  INFO(md);
  CHECK_THAT(md, Catch::Contains("| 1 | 1 ms | hardware, n = 4 (4 × 250 µs) | 2 |"));
  CHECK_THAT(md, Catch::Contains("| 2 | 16 ms | software, value 1002 (2 × 8 ms) | 1 |"));
  CHECK_THAT(md, Catch::Contains("#### 2. `lim`: LIM"));
  CHECK_THAT(md, Catch::Contains("| X | in | REAL | g.Y |"));
  CHECK_THAT(md, Catch::Contains("| X2 | in | REAL | 2.5 (parameter gain) |"));
  CHECK_THAT(md, Catch::Contains("| LU | in | REAL | 7.3 |"));
  CHECK_THAT(md, Catch::Contains("| Y | out | REAL | → avg.X, interface output T |"));
  CHECK_THAT(md, Catch::Contains("| p21500 | g.X1 | input w | p21500 ← r0063 |"));
  CHECK_THAT(md, Catch::Contains("| r21501 | lim.Y | output T | p1503 ← r21501 |"));
  CHECK_THAT(md, Catch::Contains("| r21502 | avg.Y | output slow | ? ← r21502 (not given) |"));
  CHECK_THAT(md, Catch::Contains("1. Set the sampling time of runtime group 1 to 1 ms: hardware, n = 4 (4 × 250 µs)."));
  CHECK_THAT(md, Catch::Contains("2. Assign to runtime group 1, keeping the run sequence the Openness script set: "
                                 "chart `wired`: g, lim."));
  CHECK_THAT(md, Catch::Contains("4. Assign to runtime group 2, keeping the run sequence the Openness script set: "
                                 "chart `wired`: avg."));
  // And the wire r0063 (rpm) into w (rad/s), which the script wires unscaled (issue 32); nothing else:
  // names, values, wires are the script's.
  CHECK(port::manual_steps(pc, {}).size() == 5);
  CHECK_THAT(md, Catch::Contains("5. Scale the BICO wire p21500 ← r0063 (input w)"));
  CHECK_THAT(md, Catch::Contains("sample and hold"));  // the cross-group assumption applies here
  CHECK_THAT(md, !Catch::Contains("one-cycle delay"));  // no loop in this chart
  const std::string html = port::port_sheet(pc, {"wired.xml", {}, {}}).html("x");
  CHECK_THAT(html, Catch::Contains("<td>p21500 ← r0063</td>"));
  CHECK_THAT(html, Catch::Contains("<h4>2. <code>lim</code>: LIM</h4>"));
}

TEST_CASE("port sheet CLI: --bico wires the DEML chart, Markdown or HTML, no overwrite without --force", "[port]") {
  TempDir dir;
  const std::string out = dir.file("deml.md");
  auto r = run_fbchart("export --to port-sheet charts/deml/deml.xml --bico omega_r=r0063 --bico Tl_ref=p1503 -o " + out);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string md = file_contents(out);
  CHECK_THAT(md, Catch::Contains("p21500 ← r0063"));
  CHECK_THAT(md, Catch::Contains("output Tl_ref | p1503 ← r"));
  CHECK_THAT(md, Catch::Contains("(previous cycle)"));
  CHECK(run_fbchart("export --to port-sheet charts/deml/deml.xml -o " + out).exit_code == 1);
  CHECK(run_fbchart("export --to port-sheet charts/deml/deml.xml --force -o " + out).exit_code == 0);
  r = run_fbchart("export --to port-sheet charts/deml/deml.xml --format html");
  CHECK_THAT(r.out, Catch::StartsWith("<!DOCTYPE html>"));
  CHECK(run_fbchart("export --to port-sheet charts/deml/deml.xml --bico nothing=r1").exit_code == 2);
}

TEST_CASE("openness: deterministic, nested, every block, value, interconnection and BICO wire, typed calls only",
          "[port]") {
  for (const auto& path : {source_dir() + "/charts/deml/deml.xml", source_dir() + "/charts/deml/loads/pendulum.xml"}) {
    INFO(path);
    const auto l = load(path);
    const auto pc = port::make_port_chart(*l.chart, *l.doc, {{"omega_r", "r0063"}});
    Diagnostics d;
    const auto v = port::make_nested(pc, *l.doc, d);
    INFO(diag_text(d));
    REQUIRE(v);
    const std::string cs = port::openness_csharp(pc, *v, path, {});
    CHECK(cs == port::openness_csharp(pc, *port::make_nested(pc, *l.doc, d), path, {}));
    CHECK(count(cs, " = Block(") == pc.blocks.size());
    std::size_t wires = 0;
    for (std::size_t bi = 0; bi < pc.blocks.size(); ++bi) {
      const auto& b = pc.blocks[bi];
      CHECK_THAT(cs, Catch::Contains(fmt::format("var b_{} = Block(", b.dcc_name)));
      CHECK_THAT(cs, Catch::Contains(fmt::format("\"{}\", \"{}\");", port::local_name(b), b.type->name)));
      for (std::size_t k = 0; k < b.in.size(); ++k)
        if (b.type->pins[k].dir == PinDir::In && b.in[k].kind == port::Source::Kind::Block) ++wires;
    }
    // Every block-to-block wire is a Connect: within a chart, or through a sub-chart interface (the
    // wires that cross into a sub-chart meet at its interface, so there may be fewer).
    CHECK(count(cs, "        Connect(") >= wires - 2 * v->charts.size());
    CHECK(count(cs, " = Publish(") + count(cs, "        Publish(") == port::published(pc).size());
    CHECK(count(cs, "        Move(") == pc.blocks.size() + v->charts.size() - 1);
    CHECK_THAT(cs, !Catch::Contains("dynamic"));
    CHECK_THAT(cs, !Catch::Contains("Pins["));
    CHECK_THAT(cs, !Catch::Contains("GetType().GetMethod"));
  }
  const auto l = load(source_dir() + "/charts/deml/deml.xml");
  const auto pc = port::make_port_chart(*l.chart, *l.doc, {{"omega_r", "r0063"}});
  Diagnostics d;
  const std::string cs = port::openness_csharp(pc, *port::make_nested(pc, *l.doc, d), "d", {});
  // BICO wires the parameter its publish gave, not the number the script asked for.
  CHECK(std::regex_search(cs, std::regex(R"(var q21500 = Publish\(\d+, b_error, "X2", false, 21500, )")));
  CHECK(std::regex_search(cs, std::regex(R"(Bico\(\d+, "p" \+ q21500\.Number, "r0063"\);)")));
  CHECK(std::regex_search(cs, std::regex(R"(var c_deml_load = Subchart\(\d+, c_deml, "load"\);)")));
  CHECK(std::regex_search(cs, std::regex(R"(SetReal\(\d+, b_int_e, "TI", 1000f\);  // ms, as DCC's time connectors take it)")));
  CHECK(std::regex_search(cs, std::regex(R"(Generic\(\d+, b_sum, 4\);)")));
  CHECK(std::regex_search(cs, std::regex(R"(Connect\(\d+, b_error, "X1", i_load_omega_em\);)")));
  CHECK_THAT(cs, Catch::Contains("public static int Recreate(Func<DriveObject> fetchDriveObject, string[] dcbLibraries, bool replace)"));
  CHECK_THAT(cs, Catch::Contains("\"BICO p21500 <- r0063 (omega_r)\","));  // the step, as a failure names it
}

TEST_CASE("plcopen: export -> import -> export is identical and simulates bit for bit alike", "[port]") {
  TempDir dir;
  const auto charts = shipped_charts();
  REQUIRE(charts.size() >= 3);
  int nested = 0;
  for (const auto& path : charts) {
    INFO(path);
    const auto a = load(path);
    const std::string x1 = port::plcopen_export(port::make_port_chart(*a.chart, *a.doc), a.doc.get());
    Diagnostics d;
    const auto imported = port::plcopen_import(x1, "x1.xml", {}, d);
    const std::string chart = imported.files.empty() ? std::string() : imported.files[0].second;
    // Sub-charts exported as function blocks come back as sub-chart files beside the chart.
    for (std::size_t k = 1; k < imported.files.size(); ++k) dir.write(imported.files[k].first, imported.files[k].second);
    if (x1.find("sub-charts as function blocks") != std::string::npos) ++nested;
    INFO(diag_text(d) << chart);
    REQUIRE(!chart.empty());
    // A PLCopen task runs at a fixed interval: a parameter that set a group's sampling time (sampling="Ts")
    // comes back as a parameter nothing reads, like those the original already did not read.
    std::set<std::string> unread;
    for (const auto& p : a.chart->params)
      if (p.structural || !p.unread.empty()) unread.insert(port::dcc_name(p.name));
    const auto b = load_text(chart, dir.file("imported.xml"), unread);
    const std::string x2 = port::plcopen_export(port::make_port_chart(*b.chart, *b.doc), b.doc.get());
    CHECK(x1 == x2);
    // The chart's doc and every block's comment come back (contentHeader's Comment, <documentation>).
    CHECK(b.doc->doc == a.doc->doc);
    const auto commented = [](const Loaded& l) {  // of the blocks that run (a <use> replaces a sub-chart's)
      std::multiset<std::string> v;
      for (const auto& blk : port::make_port_chart(*l.chart, *l.doc).blocks)
        if (!blk.comment.empty()) v.insert(blk.comment);
      return v;
    };
    CHECK(commented(b) == commented(a));

    // Same run: every interface output and every block output, each tick.
    REQUIRE(a.chart->base_clock_ns == b.chart->base_clock_ns);
    std::vector<std::pair<Slot, Slot>> pairs;
    for (const auto& blk : a.chart->blocks)
      for (const auto& pin : blk.type->pins) {
        const std::string n = std::string(".") + std::string(pin.name);
        const auto s = a.chart->find_signal(blk.name + n);
        // Flattened, "load.friction" comes back as "load_friction"; nested, as it was.
        auto t = b.chart->find_signal(blk.name + n);
        if (!t) t = b.chart->find_signal(port::dcc_name(blk.name) + n);
        REQUIRE(s);
        REQUIRE(t);
        pairs.push_back({s->slot, t->slot});
      }
    for (const auto& o : a.chart->outputs) {
      const auto t = b.chart->find_signal(o.name);
      REQUIRE(t);
      pairs.push_back({o.slot, t->slot});
    }
    Context ca(a.chart), cb(b.chart);
    for (int k = 0; k < 4000; ++k) {
      ca.step();
      cb.step();
      for (const auto& [sa, sb] : pairs) {
        const double va = ca.read(sa), vb = cb.read(sb);
        if (std::memcmp(&va, &vb, sizeof va) != 0) {
          FAIL_CHECK("tick " << k << ": " << va << " != " << vb);
          k = 4000;
          break;
        }
      }
    }
  }
  // deml.xml (its load), bench.xml and ideal_bench.xml (dyn, and load inside it) as function blocks.
  CHECK(nested >= 3);
}

TEST_CASE("plcopen: the export validates against the TC6 2.01 schema", "[port]") {
  const std::string xsd = source_dir() + "/../shared/plcopen/tc6_xml_v201.xsd";
  if (!fs::exists(xsd) || std::system("xmllint --version >/dev/null 2>&1") != 0) {
    WARN("skipped: " << xsd << " or xmllint is absent");
    return;
  }
  TempDir dir;
  for (const auto& path : shipped_charts()) {
    static int n = 0;
    const std::string out = dir.file(std::to_string(++n) + ".plcopen.xml");
    const auto r = run_fbchart("export --to plcopen " + path + " -o " + out);
    INFO(path << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(std::system(("xmllint --noout --schema " + xsd + " " + out + " 2>/dev/null").c_str()) == 0);
  }
}

TEST_CASE("plcopen: structure of the export, import CLI and its errors", "[port]") {
  const auto l = load_text(kWired, "wired.xml");
  const std::string x = port::plcopen_export(port::make_port_chart(*l.chart, *l.doc));
  CHECK_THAT(x, Catch::Contains("<task name=\"group1\" interval=\"T#1ms\" priority=\"1\"><pouInstance name=\"g1\" "
                                "typeName=\"wired_g1\"/></task>"));
  CHECK_THAT(x, Catch::Contains("<task name=\"group2\" interval=\"T#16ms\""));
  CHECK_THAT(x, Catch::Contains("<block localId=\"2\" width=\"120\" height=\"80\" typeName=\"DCC_LIM\" "
                                "instanceName=\"lim\" executionOrderId=\"2\">"));
  // Each DCC type is declared as a function block with its connectors; each instance as a variable.
  CHECK_THAT(x, Catch::Contains("<pou name=\"DCC_LIM\" pouType=\"functionBlock\">"));
  CHECK_THAT(x, Catch::Contains("<variable name=\"LU\"><type><REAL/></type><initialValue><simpleValue value=\"3.4028235e+38\"/>"));
  CHECK_THAT(x, Catch::Contains("<variable name=\"lim\"><type><derived name=\"DCC_LIM\"/></type></variable>"));
  CHECK_THAT(x, Catch::Contains("<expression>lim_Y</expression></outVariable>"));  // into group 2 by a global
  // Every connection has its points (Beremiz's generator reads the last), the source's output point last.
  CHECK_THAT(x, Catch::Contains("<variable formalParameter=\"X\"><connectionPointIn><relPosition x=\"0\" y=\"20\"/>"
                                "<connection refLocalId=\"1\" formalParameter=\"Y\"><position x=\"520\" y=\"180\"/>"
                                "<position x=\"640\" y=\"60\"/></connection></connectionPointIn></variable>"));
  // A DCC type with a body of runtime/port/st computes there; DCC_FINITE, its rule for REAL results, is declared once.
  CHECK_THAT(x, Catch::Contains("<pou name=\"DCC_FINITE\" pouType=\"function\">"));
  CHECK_THAT(x, Catch::Contains("<ST>\n            <xhtml:p><![CDATA[(* LIM, REAL:"));
  CHECK_THAT(x, Catch::Contains("<expression>7.3</expression>"));
  TempDir dir;
  const std::string p = dir.write("x.xml", x);
  const std::string out = dir.file("back.xml");
  auto r = run_fbchart("import plcopen " + p + " -o " + out);
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(file_contents(out), Catch::Contains("<block type=\"PT1\" name=\"avg\" group=\"2\"><pin name=\"X\" from=\"lim.Y\"/>"));
  CHECK(run_fbchart("import plcopen " + p + " -o " + out).exit_code == 1);  // exists, no --force
  const std::string broken = dir.write("broken.xml", "<project>\n  <instances>\n</project>\n");
  r = run_fbchart("import plcopen " + broken);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("broken.xml:3:"));
  r = run_fbchart("import plcopen " + dir.file("none.xml"));
  CHECK(r.exit_code == 2);  // a missing input, as every command (tests/cli/test_exit_codes.cpp)
  CHECK_THAT(r.err, Catch::Contains("cannot read '" + dir.file("none.xml") + "'"));
}

TEST_CASE("plcopen: task priorities give fbchart's order, fastest group first, where groups are numbered otherwise",
          "[port]") {
  // Group 1 is the slower one; where both are due, fbchart runs group 2 first, so its task must have the
  // higher IEC priority (the lower number), and the import must find nothing to warn of.
  const auto l = load_text(R"(<chart name="p" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="2ms"/><group number="2" sampling="1ms"/><group number="3" sampling="1ms"/></runtimeGroups>
  <interface><output name="y" from="slow.Y"/></interface>
  <blocks>
    <block type="ADD" name="slow" group="1"><pin name="X1" from="fast.Y"/></block>
    <block type="ADD" name="fast" group="2"><pin name="X1" value="1"/></block>
    <block type="ADD" name="also" group="3"><pin name="X1" from="fast.Y"/></block>
  </blocks>
</chart>)",
                           "p.xml");
  const std::string x = port::plcopen_export(port::make_port_chart(*l.chart, *l.doc));
  CHECK_THAT(x, Catch::Contains("<task name=\"group1\" interval=\"T#2ms\" priority=\"3\">"));
  CHECK_THAT(x, Catch::Contains("<task name=\"group2\" interval=\"T#1ms\" priority=\"1\">"));
  CHECK_THAT(x, Catch::Contains("<task name=\"group3\" interval=\"T#1ms\" priority=\"2\">"));
  TempDir dir;
  const auto r = run_fbchart("import plcopen " + dir.write("p.plc.xml", x) + " -o " + dir.file("back.xml"));
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(r.err.find("priority") == std::string::npos);
}

TEST_CASE("plcopen: every global has a name of its own whatever its case, and names only case tells apart are said",
          "[port]") {
  // b.Y and B.Y cross into group 2: their globals would be b_Y and B_Y (one name in IEC), and an
  // output is already called b_Y.
  const std::string c2 = R"(<chart name="c2" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/><group number="2" sampling="2ms"/></runtimeGroups>
  <interface><output name="b_Y" from="d.Y"/><output name="z" from="e.Y"/></interface>
  <blocks>
    <block type="ADD" name="b" group="1"><pin name="X1" value="1"/></block>
    <block type="ADD" name="B" group="1"><pin name="X1" value="2"/></block>
    <block type="ADD" name="d" group="1"><pin name="X1" value="3"/></block>
    <block type="ADD" name="e" group="2"><pin name="X1" from="b.Y"/><pin name="X2" from="B.Y"/></block>
  </blocks>
</chart>)";
  const auto l = load_text(c2, "c2.xml");
  std::string note;
  const std::string x = port::plcopen_export(port::make_port_chart(*l.chart, *l.doc), l.doc.get(), &note);
  CHECK(note.empty());
  // The resource's globals, compared as IEC compares them.
  const auto globals = x.substr(x.find("<globalVars"));
  std::set<std::string> seen;
  const std::regex var(R"re(<variable name="([A-Za-z_0-9]+)")re");
  for (auto it = std::sregex_iterator(globals.begin(), globals.end(), var); it != std::sregex_iterator(); ++it) {
    std::string upper = (*it)[1];
    for (char& ch : upper) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    INFO((*it)[1]);
    CHECK(seen.insert(upper).second);
  }
  CHECK(seen.size() == 4);  // b_Y, z and the two crossing signals
  // It imports again and runs as the chart does.
  TempDir dir;
  const auto r = run_fbchart("import plcopen " + dir.write("c2.plc.xml", x) + " -o " + dir.file("back.xml"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto back = run_fbchart("run " + dir.file("back.xml") + " --duration 6ms --out " + dir.file("rb"));
  const auto orig = run_fbchart("run " + dir.write("c2.xml", c2) + " --duration 6ms --out " + dir.file("ra"));
  REQUIRE(back.exit_code == 0);
  REQUIRE(orig.exit_code == 0);
  const auto data = [](const std::string& f) {
    std::string s;
    for (const auto& line : lines_of(file_contents(f)))
      if (line.rfind('#', 0) != 0) s += line + "\n";
    return s;
  };
  CHECK(data(dir.file("ra/trace.csv")) == data(dir.file("rb/trace.csv")));

  // The chart's own names that differ only in case cannot be renamed unseen: the note says so.
  const auto k = load_text(R"(<chart name="c3" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters><param name="K" value="2"/></parameters>
  <interface><input name="k"/><output name="y" from="m.Y"/></interface>
  <blocks><block type="MUL" name="m" group="1"><pin name="X1" input="k"/><pin name="X2" param="K"/></block></blocks>
</chart>)",
                           "c3.xml");
  port::plcopen_export(port::make_port_chart(*k.chart, *k.doc), k.doc.get(), &note);
  CHECK(note == "names an IEC tool reads as one variable (IEC 61131-3 names ignore case): 'K' and 'k'; rename one of "
                "each");
}

TEST_CASE("plcopen export: what Beremiz's generator and matiec need, for every shipped DCC chart", "[port][plcopen][issue34]") {
  // docs/porting.md records the by-hand proof with Beremiz and matiec; here, what runs without them.
  for (const std::string chart : {"charts/deml/deml.xml", "charts/deml/loads/linear.xml", "charts/deml/loads/pendulum.xml"}) {
    INFO(chart);
    const auto l = load_text(file_contents(source_dir() + "/" + chart), source_dir() + "/" + chart);
    const std::string x = port::plcopen_export(port::make_port_chart(*l.chart, *l.doc), l.doc.get());
    // Every DCC function block has a body (the generator stops on one without).
    CHECK(x.find("Declared without a body") == std::string::npos);
    CHECK(count_of(x, "pouType=\"functionBlock\"") == count_of(x, "<body>") - count_of(x, "pouType=\"program\"") -
                                                          count_of(x, "pouType=\"function\""));
    // IEC names: none ends in '_' (limit_ is refused), no instance or variable is named EN or after a keyword.
    std::smatch m;
    for (auto it = x.cbegin(); std::regex_search(it, x.cend(), m, std::regex(R"re((?:name|instanceName)="([^"]*)")re"));
         it = m.suffix().first) {
      const std::string n = m[1];
      CHECK_FALSE(n.empty());
      if (!n.empty()) CHECK(n.back() != '_');
      CHECK(fbc::port::iec::upper(n) != "EN");
    }
    // No empty VAR_GLOBAL, and the parameters as external constants.
    CHECK_FALSE(std::regex_search(x, std::regex(R"(<globalVars name="[a-z]+">\s*</globalVars>)")));
    CHECK_FALSE(std::regex_search(x, std::regex(R"(<externalVars>\s*</externalVars>)")));
    CHECK_THAT(x, Catch::Contains("<externalVars constant=\"true\">"));
    // Every connection carries its points.
    CHECK(x.find("\"/></connectionPointIn>") == std::string::npos);
  }
  // The DCC INT body reads its group's sampling time, which the program passes in ms.
  const auto d = load_text(file_contents(source_dir() + "/charts/deml/deml.xml"), source_dir() + "/charts/deml/deml.xml");
  const std::string x = port::plcopen_export(port::make_port_chart(*d.chart, *d.doc), d.doc.get());
  CHECK_THAT(x, Catch::Contains("<variable name=\"TA_MS\"><type><REAL/></type>"));
  CHECK_THAT(x, Catch::Contains("<variable formalParameter=\"TA_MS\">"));
}

TEST_CASE("plcopen export: PIC's EN is EN_v (IEC reserves EN for every call), and comes back as EN", "[port][plcopen][issue34]") {
  const char* kPi = R"(<chart name="pi" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface><input name="w" type="REAL"/><input name="on" type="BOOL"/><output name="y" from="pic.Y"/></interface>
  <blocks><block type="PIC" name="pic"><pin name="W1" input="w"/><pin name="KP" value="2"/><pin name="TN" value="20ms"/><pin name="EN" input="on"/></block></blocks>
</chart>
)";
  const auto l = load_text(kPi, "pi.xml");
  const std::string x = port::plcopen_export(port::make_port_chart(*l.chart, *l.doc));
  CHECK_THAT(x, Catch::Contains("<variable name=\"EN_v\"><type><BOOL/></type>"));
  CHECK_THAT(x, Catch::Contains("<variable formalParameter=\"EN_v\">"));
  CHECK_THAT(x, Catch::Contains("IF NOT EN_v THEN"));  // the body reads it so
  CHECK(x.find("name=\"EN\"") == std::string::npos);
  Diagnostics d;
  const auto back = port::plcopen_import(x, "pi.plcopen.xml", {}, d);
  INFO(diag_text(d));
  REQUIRE_FALSE(back.files.empty());
  CHECK_THAT(back.files[0].second, Catch::Contains("<pin name=\"EN\" param=\"on\"/>") || Catch::Contains("<pin name=\"EN\" input=\"on\"/>"));
}
