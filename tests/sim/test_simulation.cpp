// simulate(): where nothing looks at every tick, the ticks between trace rows run as one span
// (Context::run_ticks, native code's tick loop); the trace, the ticks and the group runs are
// those of the run tick by tick, bit for bit.
#include <catch2/catch.hpp>

#include <cstring>
#include <sstream>

#include "engine/native.hpp"
#include "runtime/sim/simulation.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

RunPlan plan_for(const CompiledChart& c, const std::string& duration, const std::string& sample) {
  std::ostringstream err;
  auto p = plan_run(c, duration, sample, {}, err);
  INFO(err.str());
  REQUIRE(p);
  return *p;
}

void expect_same_result(const RunResult& a, const RunResult& b) {
  REQUIRE(a.trace.rows() == b.trace.rows());
  REQUIRE(a.trace.signals().size() == b.trace.signals().size());
  for (std::size_t row = 0; row < a.trace.rows(); ++row) {
    REQUIRE(a.trace.tick(row) == b.trace.tick(row));
    for (std::size_t col = 0; col < a.trace.signals().size(); ++col) {
      const double x = a.trace.value(row, col), y = b.trace.value(row, col);
      if (std::memcmp(&x, &y, sizeof x) != 0) FAIL("row " << row << " column " << col << ": " << x << " vs " << y);
    }
  }
  CHECK(a.ticks == b.ticks);
  CHECK(a.runs == b.runs);
  CHECK(a.fault == b.fault);
}

}  // namespace

TEST_CASE("simulate: the ticks between trace rows run as spans, interpreted and native, with the tick-by-tick trace",
          "[sim][native]") {
  const auto c = must_compile(file_contents(source_dir() + "/bench/deml_loop.xml"));
  NativeOptions o;
  o.cache_dir = "off";
  const auto native = build_native(Context(c), o);
  REQUIRE(native->ticks() != nullptr);
  // Rows at every tick, every 7th (175 µs, across the groups' 10 and 40), every 40th; a duration
  // that is not a whole number of rows.
  for (const char* sample : {"25us", "175us", "1ms"}) {
    INFO(sample);
    RunPlan plan = plan_for(*c, "0.3001s", sample);
    plan.tick_by_tick = true;
    const RunResult ticks = simulate(c, plan);
    CHECK(ticks.spans == 0);
    CHECK(ticks.ticks == 12004);
    plan.tick_by_tick = false;
    const RunResult spans = simulate(c, plan);
    // One span to each row, and one for the ticks after the last row, if any.
    const bool tail = spans.trace.tick(spans.trace.rows() - 1) < spans.ticks - 1;
    CHECK(spans.spans == static_cast<std::int64_t>(spans.trace.rows()) + (tail ? 1 : 0));
    CHECK(tail == (std::string(sample) != "25us"));
    expect_same_result(ticks, spans);
    plan.native = native;
    const RunResult native_spans = simulate(c, plan);
    CHECK(native_spans.spans == spans.spans);
    expect_same_result(ticks, native_spans);
  }
}

TEST_CASE("simulate: a block the fault monitor watches, or a recording replayed, keeps the run tick by tick",
          "[sim]") {
  // A drive model's outputs are watched at every tick, so a fault is reported at its own tick.
  const auto c = must_compile(R"(<chart name="drive" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface><output name="t" from="sv.r0079"/></interface>
  <blocks>
    <block type="S120_SERVO" name="sv" group="1"><pin name="p1503" value="0.5"/></block>
  </blocks>
</chart>)");
  RunPlan plan = plan_for(*c, "50ms", "5ms");
  const RunResult r = simulate(c, plan);
  CHECK(r.spans == 0);
  CHECK(r.ticks == 50);
  CHECK(r.trace.rows() == 10);
}
