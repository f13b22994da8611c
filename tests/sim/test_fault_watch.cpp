// The run's fault watch: every tick, at the tick the fault happened in, whatever the trace's
// sampling (issue 16: it was looked for at trace samples only).
#include <catch2/catch.hpp>
#include <cmath>

#include "runtime/sim/fault_monitor.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

// A flywheel accelerated by 1 N·m: α = T/J = 100 rad/s², no damping, bounded at W_MAX.
std::string runaway(const std::string& w_max, const std::string& j = "0.01") {
  return R"(<chart name="runaway" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="LOAD_FLYWHEEL" name="fly">
      <pin name="T_M" value="1"/><pin name="J_EM" value=")" + j + R"("/><pin name="B_EM" value="0"/>
      <pin name="W_MAX" value=")" + w_max + R"("/>
    </block>
  </blocks>
</chart>
)";
}

}  // namespace

TEST_CASE("fault watch: the fault is reported at its tick, not at the next trace sample", "[fault][cli]") {
  TempDir tmp;
  const double w_max = 1.234, alpha = 100, ta = 1e-3;
  const std::string chart = tmp.write("runaway.xml", runaway("1.234"));
  // After the tick that starts at k·Ta the speed is α·(k+1)·Ta (constant torque, RK4 exact): the first
  // tick past W_MAX is the one that starts at floor(W_MAX/(α·Ta))·Ta.
  const double first = std::floor(w_max / (alpha * ta)) * ta;
  REQUIRE(first == Approx(0.012).margin(1e-12));
  for (const std::string sample : {"1ms", "7ms", "100ms"}) {
    CAPTURE(sample);
    const auto r = run_fbchart("run '" + chart + "' --trace fly.OMEGA --sample " + sample + " --out '" +
                               tmp.file("out" + sample) + "'");
    CHECK(r.exit_code == 1);
    CHECK(r.err.rfind("error: numeric fault at t = 0.012 s: fly.FAULT (LOAD_FLYWHEEL) is set", 0) == 0);
    CHECK(r.out.find("ran 'runaway' for 13 ms of 1 s (stopped by a fault): 13 ticks") != std::string::npos);
    CHECK(file_contents(tmp.file("out" + sample) + "/trace.csv").find("# status: incomplete: numeric fault at t = 0.012 s") !=
          std::string::npos);
  }
}

TEST_CASE("fault watch: a parameter outside the plant model sets FAULT at the first tick", "[fault][cli]") {
  TempDir tmp;
  // A constant zero inertia is refused when the chart is checked; wired, it reaches the model at run
  // time, which cannot integrate it: it uses 1e-9 kg·m² to stay finite, and says so.
  const std::string chart = tmp.write("zero_j.xml", R"(<chart name="zero_j" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="R_LR" name="j"><pin name="X" value="0"/></block>
    <block type="LOAD_FLYWHEEL" name="fly"><pin name="T_M" value="1"/><pin name="J_EM" from="j.Y"/></block>
  </blocks>
</chart>
)");
  const auto r = run_fbchart("run '" + chart + "' --trace fly.OMEGA --sample 100ms --out '" + tmp.file("out") + "'");
  CHECK(r.exit_code == 1);
  CHECK(r.err.rfind("error: numeric fault at t = 0 s: fly.FAULT (LOAD_FLYWHEEL) is set", 0) == 0);
}

TEST_CASE("fault watch: it watches the plant and drive models' outputs only, however many free blocks", "[fault]") {
  // Free blocks never yield NaN or INF (tests/blocks), so the per-tick watch must not grow with them:
  // a chart of 2000 free REAL blocks beside one flywheel watches the flywheel's outputs alone.
  std::string blocks;
  for (int k = 0; k < 2000; ++k)
    blocks += "<block type=\"ADD\" name=\"a" + std::to_string(k) + "\"><pin name=\"X1\" value=\"1\"/></block>\n";
  const std::string flywheel = runaway("100");
  const std::string big = std::string(flywheel).insert(flywheel.find("<block "), blocks);
  const auto one = must_compile(flywheel), many = must_compile(big);
  REQUIRE(many->blocks.size() == 2001);
  std::size_t outputs = 0;  // the flywheel's REAL and LREAL outputs and its FAULT flag
  for (const PinSpec& p : one->blocks[0].type->pins) {
    const bool real = p.type == DataType::REAL || p.type == DataType::LREAL;
    outputs += p.dir == PinDir::Out && (real || p.name == "FAULT") ? 1 : 0;
  }
  CHECK(outputs >= 2);
  CHECK(FaultMonitor(*one).watched() == outputs);
  CHECK(FaultMonitor(*many).watched() == outputs);
  CHECK(FaultMonitor(*must_compile(file_contents(source_dir() + "/bench/deml_loop.xml"))).watched() == 0);
}
