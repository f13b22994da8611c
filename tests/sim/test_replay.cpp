// Recorded traces replayed into a chart: a chart's own trace of an input
// reproduces the original run bit for bit; linear interpolation against closed
// form; the cyclic path allocates nothing.
#include <catch2/catch.hpp>
#include <sstream>

#include "engine/compiler.hpp"
#include "engine/context.hpp"
#include "runtime/sim/replay.hpp"
#include "runtime/sim/simulation.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/support/chart_fixture.hpp"
#include "tests/support/replay_charts.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

std::shared_ptr<const CompiledChart> compile_at(const std::string& path) {
  Diagnostics d;
  auto c = compile_file(path, {}, d);
  INFO(diag_text(d));
  REQUIRE(c);
  return c;
}

std::shared_ptr<const Replay> replay_of(const CompiledChart& c, const std::string& csv, const ReplayOptions& o = {}) {
  std::string why;
  const auto t = read_trace_csv(csv, "rec.csv", &why);
  INFO(why);
  REQUIRE(t);
  std::vector<std::string> errors, warnings;
  auto r = Replay::make(c, *t, "rec.csv", "", o, &errors, &warnings);
  for (const auto& e : errors) UNSCOPED_INFO(e);
  REQUIRE(r);
  return r;
}

RunPlan plan_for(const CompiledChart& c, const std::string& duration, const std::vector<std::string>& trace) {
  std::ostringstream err;
  auto p = plan_run(c, duration, "250us", trace, err);
  INFO(err.str());
  REQUIRE(p);
  return *p;
}

}  // namespace

TEST_CASE("replay: a chart's own trace of its input reproduces the run bit for bit (hold, base clock)",
          "[sim][replay]") {
  TempDir dir;
  dir.write("inner.xml", kReplayInner);
  const auto wrap = compile_at(dir.write("wrap.xml", kReplayWrapper));
  const auto inner = compile_at(dir.file("inner.xml"));
  const RunResult original = simulate(wrap, plan_for(*wrap, "0.4s", {"u", "y", "f"}));
  REQUIRE_FALSE(original.fault);
  const auto rec = replay_of(*inner, original.trace.csv(wrap->base_clock_ns));
  CHECK(rec->describe() == "u (hold)");
  CHECK(replay_duration_ns({rec}, inner->base_clock_ns) == 400'000'000);

  RunPlan plan = plan_for(*inner, "0.4s", {"u", "y", "f"});
  plan.inputs = {rec};
  const RunResult again = simulate(inner, plan);
  REQUIRE(again.trace.rows() == original.trace.rows());
  REQUIRE(again.trace.rows() == 1600);
  for (std::size_t r = 0; r < again.trace.rows(); ++r)
    for (std::size_t k = 0; k < 3; ++k) {
      INFO("row " << r << " column " << k);
      REQUIRE(again.trace.value(r, k) == original.trace.value(r, k));  // exact: bit for bit
    }
  CHECK(again.trace.value(1599, 1) != 0);  // it did integrate something
  CHECK(again.inputs == std::vector<std::string>{"inputs: rec.csv sha256: u (hold)"});
}

TEST_CASE("replay: linear interpolation between samples against closed form", "[sim][replay]") {
  TempDir dir;
  const auto inner = compile_at(dir.write("inner.xml", kReplayInner));
  // u = i² at t = i ms; linearly in between: i² + (2i + 1)·f at t = (i + f) ms, exact in float here.
  std::string csv = "time [ms],u [rad/s]\n";
  for (int i = 0; i <= 20; ++i) csv += std::to_string(i) + "," + std::to_string(i * i) + "\n";
  ReplayOptions o;
  o.interp = Interp::Linear;
  const auto rec = replay_of(*inner, csv, o);
  CHECK(rec->describe() == "u (linear)");
  CHECK(rec->end_ns() == 21'000'000);  // the last sample is held for one more step
  Context ctx(inner);
  Replay::Player player(*rec);
  const Slot u = inner->find_signal("u")->slot;
  for (int k = 0; k < 84; ++k) {
    player.apply(ctx);
    const int i = k / 4;
    const double f = (k % 4) / 4.0;
    const double want = i < 20 ? i * i + (2 * i + 1) * f : 400;  // held after the last sample
    INFO("tick " << k);
    REQUIRE(ctx.read(u) == static_cast<float>(want));
    ctx.step();
  }
  // Hold: the sample at or before each tick.
  const auto held = replay_of(*inner, csv);
  Context ctx2(inner);
  Replay::Player p2(*held);
  for (int k = 0; k < 84; ++k) {
    p2.apply(ctx2);
    REQUIRE(ctx2.read(u) == (k / 4) * (k / 4));
    ctx2.step();
  }
}

TEST_CASE("replay: units convert to the input's (rpm to rad/s), a recording longer than the run is fine",
          "[sim][replay]") {
  TempDir dir;
  const auto inner = compile_at(dir.write("inner.xml", kReplayInner));
  const auto rec = replay_of(*inner, "Time [ms];u [rpm]\n0;60\n1;120\n2;0\n3;0\n");
  CHECK(rec->describe() == "u (hold, from rpm)");
  Context ctx(inner);
  Replay::Player p(*rec);
  p.apply(ctx);
  CHECK(ctx.read(inner->find_signal("u")->slot) == Approx(2 * 3.14159265358979).epsilon(1e-7));
  CHECK(check_replay_covers({rec}, 16, inner->base_clock_ns).empty());        // 0 ... 3.75 ms
  CHECK_FALSE(check_replay_covers({rec}, 17, inner->base_clock_ns).empty());  // a tick at 4 ms
}

TEST_CASE("replay: the per-tick path allocates nothing", "[sim][replay][hotpath]") {
  TempDir dir;
  const auto inner = compile_at(dir.write("inner.xml", kReplayInner));
  std::string csv = "time [s],u [rad/s]\n";
  for (int i = 0; i <= 1000; ++i) csv += std::to_string(i * 0.001) + "," + std::to_string(i % 7) + "\n";
  ReplayOptions o;
  o.interp = Interp::Linear;
  const auto rec = replay_of(*inner, csv, o);
  Context ctx(inner);
  Replay::Player p(*rec);
  const std::size_t before = allocations();
  for (int k = 0; k < 4000; ++k) {
    p.apply(ctx);
    ctx.step();
  }
  CHECK(allocations() == before);
}

TEST_CASE("experiment: a tracking frequency the chart's instants cannot resolve is an error at the experiment",
          "[experiment]") {
  // fig15 fits ωr and ωem at 10 Hz at the DCC chart's 1 ms instants (Nyquist 500 Hz), from 3 s to 4 s.
  const std::string path = source_dir() + "/charts/experiments/fig15.xml";
  const std::string text = file_contents(path);
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    Diagnostics d;
    compile_xml(t, d, {}, path);
    return diag_text(d);
  };
  CHECK(with("frequency=\"10Hz\"", "frequency=\"499Hz\"").find("error") == std::string::npos);
  CHECK_THAT(with("frequency=\"10Hz\"", "frequency=\"500Hz\""),
             Catch::Contains("frequency 500 Hz is at or above 500 Hz, the Nyquist frequency of the chart's instants "
                             "(every 1 ms)"));
  CHECK_THAT(with("frequency=\"10Hz\"", "frequency=\"0.5Hz\""),
             Catch::Contains("the fit window (3 s to the end, 1 s) holds less than one period"));
}
