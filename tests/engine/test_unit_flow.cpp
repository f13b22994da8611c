// Units that flow through free blocks (engine/compile_units.cpp, issue 33): an output whose type
// declares no unit takes the one its inputs share (ADD, SUB, LIM, PT1), INT's time integral with
// TI = 1 s, and a warning, with the factor, where they disagree.
#include <catch2/catch.hpp>

#include <numbers>
#include <string>

#include "engine/compiler.hpp"
#include "engine/context.hpp"
#include "engine/units.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

std::string flow_unit(const CompiledChart& c, const char* name) {
  const auto s = c.find_signal(name);
  REQUIRE(s);
  return s->unit;
}

const char* kServo = R"(<chart name="servo" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/><group number="2" sampling="4ms"/></runtimeGroups>
  <parameters>
    <param name="Kv" value="30" unit="1/s"/>
    <param name="F_max" value="2kN" unit="N"/>
  </parameters>
  <interface>
    <input name="w_ref" type="REAL" unit="rad/s"/>
    <input name="w" type="REAL" unit="rad/s"/>
    <input name="F" type="REAL" unit="N"/>
    <output name="pos" from="pos.Y"/>
  </interface>
  <blocks>
    <block type="SUB" name="e" group="1"><pin name="X1" input="w_ref"/><pin name="X2" input="w"/></block>
    <block type="PT1" name="e_f" group="1"><pin name="X" from="e.Y"/><pin name="T" value="4ms"/></block>
    <block type="ADD" name="sum" group="1"><pin name="X1" from="e_f.Y"/><pin name="X2" value="0.5"/></block>
    <block type="INT" name="pos" group="2"><pin name="X" from="sum.Y"/><pin name="TI" value="1s"/></block>
    <block type="INT" name="scaled" group="2"><pin name="X" from="sum.Y"/><pin name="TI" value="20ms"/></block>
    <block type="DIF" name="rate" group="2"><pin name="X" from="pos.Y"/><pin name="TD" value="1000ms"/></block>
    <block type="LIM" name="f_lim" group="1"><pin name="X" input="F"/><pin name="LU" param="F_max"/></block>
    <block type="MUL" name="kv_e" group="1"><pin name="X1" param="Kv"/><pin name="X2" from="e.Y"/></block>
    <block type="ADD" name="after_mul" group="1"><pin name="X1" from="kv_e.Y"/></block>
  </blocks>
</chart>)";

}  // namespace

TEST_CASE("unit flow: ADD, SUB, LIM and PT1 give their inputs' unit, INT with TI = 1 s the integral's",
          "[engine][units][issue33]") {
  Diagnostics d;
  const auto c = compile_xml(kServo, d);
  INFO(diag_text(d));
  REQUIRE(c);
  CHECK(d.warning_count() == 0);
  CHECK(flow_unit(*c, "e.Y") == "rad/s");       // SUB of two speeds
  CHECK(flow_unit(*c, "e_f.Y") == "rad/s");     // PT1 of it
  CHECK(flow_unit(*c, "sum.Y") == "rad/s");     // ADD with a bare literal: the literal has none
  CHECK(flow_unit(*c, "pos.Y") == "rad");       // ∫ rad/s dt with TI = 1 s, across groups
  CHECK(flow_unit(*c, "scaled.Y") == "rad/s");  // ∫X dt / TI keeps X's unit
  CHECK(flow_unit(*c, "rate.Y") == "rad/s");    // 1 s · d(rad)/dt
  CHECK(flow_unit(*c, "f_lim.Y") == "N");       // LIM of a force with a limit in N
  CHECK(flow_unit(*c, "kv_e.Y").empty());       // a product: fbchart does not multiply units
  CHECK(flow_unit(*c, "after_mul.Y").empty());
  CHECK(flow_unit(*c, "pos") == "rad");         // an interface output that declares none
  CHECK(flow_unit(*c, "pos.X") == "rad/s");     // an input shows what it reads
  CHECK(flow_unit(*c, "f_lim.QU").empty());     // a BOOL follows nothing
}

TEST_CASE("unit flow: inputs in different units are a warning with the factor, and no unit",
          "[engine][units][issue33]") {
  const char* chart = R"(<chart name="mix" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface>
    <input name="n" type="REAL" unit="rpm"/>
    <input name="w" type="REAL" unit="rad/s"/>
    <input name="T" type="REAL" unit="N·m"/>
  </interface>
  <blocks>
    <block type="ADD" name="speeds"><pin name="X1" input="w"/><pin name="X2" input="n"/></block>
    <block type="SUB" name="odd"><pin name="X1" input="w"/><pin name="X2" input="T"/></block>
  </blocks>
</chart>)";
  Diagnostics d;
  const auto c = compile_xml(chart, d);
  REQUIRE(c);
  const std::string text = diag_text(d);
  INFO(text);
  CHECK(d.warning_count() == 2);
  CHECK_THAT(text, Catch::Contains("block 'speeds' (ADD): X1 is in rad/s and X2 in rpm (1 rpm = 0.10472 rad/s)"));
  CHECK_THAT(text, Catch::Contains("block 'odd' (SUB): X1 is in rad/s and X2 in N·m (N·m and rad/s measure "
                                   "different quantities)"));
  CHECK(flow_unit(*c, "speeds.Y").empty());
  CHECK(flow_unit(*c, "odd.Y").empty());
  // The factor quoted is the one the converter uses.
  CHECK(*unit_factor("rpm", "rad/s") == Approx(std::numbers::pi / 30).epsilon(1e-15));
}

TEST_CASE("unit flow: an inferred unit reaching a connector that declares another is a warning",
          "[engine][units][issue33]") {
  const char* chart = R"(<chart name="m" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface><input name="n" type="REAL" unit="rpm"/></interface>
  <blocks>
    <block type="PT1" name="n_f"><pin name="X" input="n"/><pin name="T" value="2ms"/></block>
    <block type="R_LR" name="n_lr"><pin name="X" from="n_f.Y"/></block>
    <block type="MECH_RIGID" name="m"><pin name="T_M" from="n_lr.Y"/></block>
  </blocks>
</chart>)";
  Diagnostics d;
  const auto c = compile_xml(chart, d);
  const std::string text = diag_text(d);
  INFO(text);
  if (!c) FAIL("the chart should compile: " << text);
  CHECK_THAT(text, Catch::Contains("m.T_M (MECH_RIGID): 'n_lr.Y' is in rpm (as its inputs are), where T_M takes "
                                   "N·m (rpm and N·m measure different quantities)"));
  CHECK(flow_unit(*c, "n_lr.Y") == "rpm");
  CHECK_THAT(text, Catch::Contains("measure different quantities"));
}

TEST_CASE("unit algebra: a time integral and a time derivative", "[engine][units][issue33]") {
  CHECK(unit_times_second("rad/s") == "rad");
  CHECK(unit_times_second("m/s²") == "m/s");
  CHECK(unit_times_second("mm/s") == "mm");
  CHECK(unit_times_second("1/s") == "");
  CHECK_FALSE(unit_times_second("rpm"));
  CHECK_FALSE(unit_times_second("N·m"));
  CHECK(unit_per_second("rad") == "rad/s");
  CHECK(unit_per_second("rad/s") == "rad/s²");
  CHECK(unit_per_second("m") == "m/s");
  CHECK_FALSE(unit_per_second("N"));
  CHECK_FALSE(unit_per_second(""));
  CHECK_FALSE(unit_factor("N", "rad/s"));
  CHECK(*unit_factor("kN", "N") == 1000);
}

TEST_CASE("unit flow: PROFILE values with units are taken in SI and give the profile its unit",
          "[engine][units][issue33]") {
  const char* chart = R"(<chart name="p" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="PROFILE" name="n_ref">
      <pin name="T1" value="0s"/><pin name="Y1" value="0rpm"/>
      <pin name="T2" value="10ms"/><pin name="Y2" value="1500rpm"/>
    </block>
    <block type="ADD" name="w"><pin name="X1" from="n_ref.Y"/><pin name="X2" value="0.5rad/s"/></block>
  </blocks>
</chart>)";
  Diagnostics d;
  const auto c = compile_xml(chart, d);
  INFO(diag_text(d));
  REQUIRE(c);
  CHECK(d.warning_count() == 0);
  CHECK(flow_unit(*c, "n_ref.Y") == "rad/s");
  CHECK(flow_unit(*c, "w.Y") == "rad/s");
  Context ctx(c);
  ctx.run_ticks(20);
  // 1500 rpm = 50π rad/s, held from 10 ms on; REAL arithmetic.
  CHECK(ctx.read(c->find_signal("n_ref.Y")->slot) == Approx(1500 * std::numbers::pi / 30).epsilon(1e-6));
  CHECK(ctx.read(c->find_signal("w.Y")->slot) == Approx(1500 * std::numbers::pi / 30 + 0.5).epsilon(1e-6));

  // A value with a unit on an input no output follows (a factor of MUL) is still refused.
  std::string mul = chart;
  mul.replace(mul.find("type=\"ADD\""), 10, "type=\"MUL\"");
  Diagnostics d2;
  CHECK_FALSE(compile_xml(mul, d2));
  CHECK_THAT(diag_text(d2), Catch::Contains("unit 'rad/s' given for a value without unit; write a plain number"));
}
