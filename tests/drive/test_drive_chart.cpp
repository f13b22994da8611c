// The drive set in a chart: DUT, dynamometer and shaft in the 125 µs group, a
// 1 ms DCC group writing the dynamometer torque setpoint as a chart would.
#include <catch2/catch.hpp>
#include <cmath>

#include "engine/context.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

TEST_CASE("a bench chart: DUT ramps against a dynamometer load, no feedback warnings", "[drive][chart]") {
  const char* xml = R"(
<chart name="bench" baseClock="125us">
  <runtimeGroups>
    <group number="1" sampling="125us"/>
    <group number="2" sampling="1ms"/>
  </runtimeGroups>
  <blocks>
    <block type="S120_INDUCTION" name="dut" group="1">
      <pin name="p1070" value="600rpm"/>
      <pin name="p1462" value="21ms"/>
      <pin name="OMEGA" from="shaft.OMEGA"/>
      <pin name="PHI" from="shaft.PHI"/>
    </block>
    <block type="S120_SERVO" name="dyno" group="1">
      <pin name="p1503" from="tl.Y"/>
      <pin name="OMEGA" from="shaft.OMEGA"/>
      <pin name="PHI" from="shaft.PHI"/>
    </block>
    <block type="MECH_RIGID" name="shaft" group="1">
      <pin name="T_M" from="dut.M_ACT"/>
      <pin name="T_L" from="dyno.M_ACT"/>
    </block>
    <block type="ADD" name="tl" group="2">
      <pin name="X1" value="2"/>
    </block>
  </blocks>
</chart>)";
  Diagnostics d;
  const auto c = compile_xml(xml, d);
  INFO(diag_text(d));
  REQUIRE(c);
  CHECK(d.warning_count() == 0);  // drive -> shaft -> drive is sampling of plant blocks, not a feedback delay
  Context ctx(c);
  auto value = [&](const char* name) {
    const auto s = ctx.chart().find_signal(name);
    REQUIRE(s);
    return ctx.read(s->slot);
  };
  ctx.run_ticks(8000 * 2);  // 2 s: the 1.25 s ramp reaches 600 rpm after 0.5 s
  // steady state: the DUT holds 600 rpm against the 2 N·m load plus B·ω of the bench
  const double w = 600 * 6.283185307179586 / 60;
  CHECK(value("dut.r0063") == Approx(600).epsilon(1e-4));
  CHECK(value("shaft.OMEGA") == Approx(w).epsilon(1e-4));
  CHECK(value("dyno.r0080") == Approx(2).epsilon(1e-5));
  CHECK(value("dut.r0080") == Approx(2 + 0.01 * w).epsilon(1e-4));
  CHECK(value("shaft.FAULT") == 0);
}
