// Sub-charts: expansion through the interface, parameter overrides and
// bindings, group mapping, and the errors of missing and recursive files.
#include <catch2/catch.hpp>

#include <algorithm>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "engine/context.hpp"
#include "engine/loader.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

// A first-order load: J·dω/dt = T − B·ω, with 1/J given as invJ.
const char* kLoad = R"(<chart name="load" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters>
    <param name="invJ" value="1"/>
    <param name="B" value="0" unit="N·m·s/rad"/>
  </parameters>
  <interface>
    <input name="T" unit="N·m"/>
    <output name="omega" unit="rad/s" from="integ.Y"/>
    <output name="accel" from="acc.Y"/>
  </interface>
  <blocks>
    <block type="MUL" name="fr"><pin name="X1" from="integ.Y"/><pin name="X2" param="B"/></block>
    <block type="SUB" name="net"><pin name="X1" input="T"/><pin name="X2" from="fr.Y"/></block>
    <block type="MUL" name="acc"><pin name="X1" from="net.Y"/><pin name="X2" param="invJ"/></block>
    <block type="INT" name="integ"><pin name="X" from="acc.Y"/><pin name="TI" value="1s"/></block>
  </blocks>
</chart>
)";

const char* kMain = R"(<chart name="main" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/><group number="2" sampling="2ms"/></runtimeGroups>
  <parameters><param name="invJ2" value="4"/></parameters>
  <interface>
    <input name="torque" unit="N·m" default="2"/>
    <output name="w_a" unit="rad/s" from="a.omega"/>
  </interface>
  <blocks>
    <subchart name="a" file="load.xml">
      <param name="invJ" value="10"/>
      <param name="B" value="0.5"/>
      <pin name="T" input="torque"/>
    </subchart>
    <subchart name="b" file="load.xml" group="2">
      <param name="invJ" param="invJ2"/>
      <pin name="T" from="a.accel"/>
    </subchart>
  </blocks>
</chart>
)";

// The load's recursion as the blocks compute it, in float.
struct LoadModel {
  float w = 0, acc = 0;
  void step(float t, float invj, float b, float ta) {
    const float fr = w * b * 1.0f * 1.0f;
    acc = (t - fr) * invj * 1.0f * 1.0f;
    w = w + (ta / 1.0f) * acc;
  }
};

}  // namespace

TEST_CASE("sub-charts expand through their interface with parameter overrides", "[engine][subchart]") {
  TempDir dir;
  dir.write("load.xml", kLoad);
  const std::string main = dir.write("main.xml", kMain);
  CompileOptions o;
  o.overrides = {{"invJ2", "3"}};
  Diagnostics d;
  const auto c = compile_file(main, o, d);
  INFO(diag_text(d));
  REQUIRE(c);
  // Both instances' inner loop (fr reads integ of the previous cycle) is reported, with qualified names.
  CHECK(d.warning_count() == 2);
  CHECK_THAT(diag_text(d), Catch::Contains("load.xml:13:") && Catch::Contains("feedback loop a.fr -> a.net -> "
                                                                                "a.acc -> a.integ -> a.fr"));
  REQUIRE(c->find_signal("a.integ.Y"));
  REQUIRE(c->find_signal("b.omega"));
  CHECK(c->find_param("a.invJ")->value == 10);
  CHECK(c->find_param("b.invJ") == nullptr);  // bound to invJ2, not a parameter of its own
  CHECK(c->find_param("invJ2")->value == 3);
  // b runs in group 2 (2 ms) by its group attribute.
  const auto& g2 = c->groups[1];
  CHECK(g2.number == 2);
  REQUIRE(g2.sequence.size() == 4);
  CHECK(c->blocks[g2.sequence[0]].name == "b.fr");

  Context ctx(c);
  LoadModel a, b;
  for (int k = 0; k < 200; ++k) {
    ctx.step();  // 125 µs ticks: group 1 every 8th, group 2 every 16th
    if (k % 8 == 0) a.step(2.0f, 10.0f, 0.5f, 0.001f);
    if (k % 16 == 0) b.step(a.acc, 3.0f, 0.0f, 0.002f);
    REQUIRE(ctx.read(c->find_signal("w_a")->slot) == static_cast<double>(a.w));
    REQUIRE(ctx.read(c->find_signal("b.omega")->slot) == static_cast<double>(b.w));
  }
  CHECK(a.w > 0.4f);  // 2 N·m on 0.1 kg·m² for 25 ms, minus friction
}

TEST_CASE("sub-chart errors: missing file, recursion, unknown parameter and input, open input", "[engine][subchart]") {
  TempDir dir;
  dir.write("load.xml", kLoad);
  SECTION("missing file") {
    const auto p = dir.write("m.xml", R"(<chart name="m" baseClock="1ms">
<runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
<blocks><subchart name="s" file="nope.xml"/></blocks>
</chart>)");
    Diagnostics d;
    CHECK_FALSE(compile_file(p, {}, d));
    CHECK_THAT(diag_text(d), Catch::Contains("m.xml:3:28: error: cannot read chart file") &&
                                 Catch::Contains("nope.xml': no such file"));
  }
  SECTION("recursion") {
    dir.write("r1.xml", R"(<chart name="r1" baseClock="1ms">
<runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
<blocks><subchart name="s" file="r2.xml"/></blocks>
</chart>)");
    dir.write("r2.xml", R"(<chart name="r2" baseClock="1ms">
<runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
<blocks>
  <subchart name="back" file="r1.xml"/>
</blocks>
</chart>)");
    Diagnostics d;
    CHECK_FALSE(compile_file(dir.file("r1.xml"), {}, d));
    CHECK_THAT(diag_text(d), Catch::Contains("r2.xml:4:25: error: sub-chart recursion: r1.xml -> r2.xml -> r1.xml"));
  }
  SECTION("interface errors") {
    const auto p = dir.write("m.xml", R"(<chart name="m" baseClock="1ms">
<runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
<blocks>
  <subchart name="s" file="load.xml">
    <param name="invj" value="2"/>
    <pin name="Tq" value="1"/>
  </subchart>
</blocks>
</chart>)");
    Diagnostics d;
    CHECK_FALSE(compile_file(p, {}, d));
    const auto t = diag_text(d);
    CHECK_THAT(t, Catch::Contains("m.xml:5:5: error: <param> invj: sub-chart 's' (load) has no parameter 'invj'; did you "
                                  "mean 'invJ'?"));
    CHECK_THAT(t, Catch::Contains("m.xml:6:5: error: <pin> s.Tq: sub-chart 's' has no input 'Tq'; did you mean 'T'?"));
    CHECK_THAT(t, Catch::Contains("m.xml:4:3: error: <subchart> 's': input 'T' (REAL) is not connected and has no "
                                  "default"));
  }
  SECTION("group times disagree") {
    const auto p = dir.write("m.xml", R"(<chart name="m" baseClock="125us">
<runtimeGroups><group number="1" sampling="4ms"/></runtimeGroups>
<blocks><subchart name="s" file="load.xml"><pin name="T" value="1"/></subchart></blocks>
</chart>)");
    Diagnostics d;
    CHECK_FALSE(compile_file(p, {}, d));
    CHECK_THAT(diag_text(d), Catch::Contains("group 1 is 1 ms in this sub-chart but 4 ms in the chart that runs it"));
  }
}

TEST_CASE("<use> swaps a nested sub-chart's file and sets its parameters", "[engine][subchart]") {
  // The shipped DEML chart with its linear load swapped for the pendulum, from one level up.
  TempDir dir;
  const std::string deml = source_dir() + "/charts/deml/deml.xml";
  const std::string pend = source_dir() + "/charts/deml/loads/pendulum.xml";
  const auto p = dir.write("top.xml", R"(<chart name="top" baseClock="125us">
<runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
<blocks>
  <subchart name="dyn" file=")" + deml + R"(">
    <use subchart="load" file=")" + pend + R"(">
      <param name="mem" value="1.5"/>
    </use>
    <pin name="omega_r" value="0"/>
    <pin name="Tm_hat" value="0"/>
  </subchart>
</blocks>
</chart>)");
  Diagnostics d;
  const auto c = compile_file(p, {}, d);
  INFO(diag_text(d));
  REQUIRE(c);
  REQUIRE(c->find_param("dyn.load.mem"));
  CHECK(c->find_param("dyn.load.mem")->value == 1.5);
  CHECK(c->find_signal("dyn.load.phi_em"));  // only the pendulum has an angle
  // Jem by (14): (2/5)·m·R² + m·l² with m = 1.5, R = 0.242, l = 0.21
  Context ctx(c);
  ctx.step();
  CHECK(ctx.read(c->find_signal("dyn.load.Jem")->slot) == Approx(0.4 * 1.5 * 0.242 * 0.242 + 1.5 * 0.21 * 0.21).epsilon(1e-6));

  const auto bad = dir.write("bad.xml", R"(<chart name="bad" baseClock="125us">
<runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
<blocks>
  <subchart name="dyn" file=")" + deml + R"(">
    <use subchart="lod"><param name="Jem" value="1"/></use>
    <use subchart="load"><param name="mass" value="1"/></use>
  </subchart>
</blocks>
</chart>)");
  Diagnostics db;
  CHECK_FALSE(compile_file(bad, {}, db));
  CHECK_THAT(diag_text(db), Catch::Contains("bad.xml:5:5: error: <use> subchart=\"lod\": no sub-chart instance 'lod' "
                                            "in chart 'deml'; did you mean 'load'?"));
  CHECK_THAT(diag_text(db), Catch::Contains("bad.xml:6:26: error: <param> mass: sub-chart 'dyn.load' (linear_load) "
                                            "has no parameter 'mass'"));
}

TEST_CASE("the signal table is sorted by name and holds every connector, parameter and interface name",
          "[engine][subchart][signals]") {
  // Names chosen to interleave: a block "a" beside sub-chart "a"'s blocks is impossible, but "a0", "a_x" and
  // parameters and interface names sort between them.
  TempDir dir;
  dir.write("load.xml", kLoad);
  const std::string main = dir.write("main.xml", R"(<chart name="main" baseClock="125us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters><param name="a_p" value="4"/><param name="Z" value="1"/></parameters>
  <interface>
    <input name="a0_in" unit="N·m" default="2"/>
    <output name="a_w" unit="rad/s" from="a.omega"/>
  </interface>
  <blocks>
    <block type="ADD" name="a0"><pin name="X1" input="a0_in"/></block>
    <subchart name="a" file="load.xml"><pin name="T" from="a0.Y"/></subchart>
    <block type="MUL" name="a_x"><pin name="X1" from="a.omega"/><pin name="X2" param="a_p"/></block>
    <block type="LIM" name="B"><pin name="X" from="a_x.Y"/></block>
  </blocks>
</chart>
)");
  Diagnostics d;
  const auto c = compile_file(main, {}, d);
  INFO(diag_text(d));
  REQUIRE(c);
  const std::vector<std::string> names = c->signal_names();
  CHECK(std::is_sorted(names.begin(), names.end()));
  // independently: every block's connectors, the parameters, the interface and the sub-chart's outputs
  std::vector<std::string> expected;
  for (const auto& b : c->blocks)
    for (const auto& p : b.type->pins) expected.push_back(b.name + "." + std::string(p.name));
  for (const auto& p : c->params) expected.push_back(p.name);
  for (const char* n : {"a0_in", "a_w", "a.omega", "a.accel"}) expected.push_back(n);
  std::sort(expected.begin(), expected.end());
  std::vector<std::string> have = names;
  have.erase(std::unique(have.begin(), have.end()), have.end());
  INFO(fmt::format("have: {}\nexpected: {}", fmt::join(have, " "), fmt::join(expected, " ")));
  CHECK(have == expected);
  for (const auto& n : names) {
    const auto s = c->find_signal(n);
    REQUIRE(s);
    CHECK(s->name == n);
  }
  CHECK(c->find_signal("a.integ.Y")->slot == c->find_signal("a_w")->slot);
}

TEST_CASE("sub-chart files from memory: read through ChartFiles, a missing one said so", "[subchart]") {
  const std::string top = R"(<chart name="top" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="ADD" name="src" group="1"><pin name="X1" value="2"/></block>
    <subchart name="s" file="lib/gain.xml" group="1"><pin name="u" from="src.Y"/></subchart>
  </blocks>
</chart>
)";
  const std::string gain = R"(<chart name="gain" baseClock="1ms">
  <interface><input name="u"/><output name="y" from="m.Y"/></interface>
  <blocks><block type="MUL" name="m"><pin name="X1" input="u"/><pin name="X2" value="3"/></block></blocks>
</chart>
)";
  std::vector<std::string> asked;
  const fbc::ChartFiles files = [&](const std::string& path) -> std::optional<std::string> {
    asked.push_back(path);
    if (path == "/mem/lib/gain.xml") return gain;
    return std::nullopt;
  };
  fbc::Diagnostics d;
  const auto doc = fbc::load_chart_text(top, "/mem/top.xml", d, files);
  INFO(fbc::testing::diag_text(d));
  REQUIRE(doc);
  CHECK(asked == std::vector<std::string>{"/mem/lib/gain.xml"});
  const auto c = fbc::compile(*doc, {}, d);
  INFO(fbc::testing::diag_text(d));
  REQUIRE(c);
  fbc::Context ctx(c);
  ctx.step();
  CHECK(ctx.read(c->find_signal("s.m.Y")->slot) == 6.0);

  std::string other = top;
  other.replace(other.find("lib/gain.xml"), 12, "lib/none.xml");
  fbc::Diagnostics d2;
  CHECK(!fbc::load_chart_text(other, "/mem/top.xml", d2, files));
  INFO(fbc::testing::diag_text(d2));
  CHECK(fbc::testing::diag_text(d2).find("/mem/top.xml:5:24: error: cannot read chart file '/mem/lib/none.xml': no such file") !=
        std::string::npos);
}
