// fbchart timing: the load arithmetic against hand computation, the target
// file format, the host measurement's chart copies.
#include <catch2/catch.hpp>

#include <string>

#include "engine/context.hpp"
#include "runtime/sim/host_timing.hpp"
#include "runtime/io/target.hpp"
#include "runtime/sim/timing.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

struct GroupSpec {
  const char* sampling;
  int adds;
  int subs = 0;
};

// A chart of chained ADD (and SUB) blocks, one runtime group per spec.
std::string chart_xml(const std::vector<GroupSpec>& groups) {
  std::string x = "<chart name=\"load\" baseClock=\"125us\"><runtimeGroups>";
  for (std::size_t g = 0; g < groups.size(); ++g)
    x += "<group number=\"" + std::to_string(g + 1) + "\" sampling=\"" + groups[g].sampling + "\"/>";
  x += "</runtimeGroups><blocks>";
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::string gn = std::to_string(g + 1);
    for (int k = 0; k < groups[g].adds + groups[g].subs; ++k) {
      const std::string name = "b" + gn + "_" + std::to_string(k);
      x += "<block type=\"" + std::string(k < groups[g].adds ? "ADD" : "SUB") + "\" name=\"" + name + "\" group=\"" +
           gn + "\"><pin name=\"X1\" value=\"1\"/>";
      if (k > 0) x += "<pin name=\"X2\" from=\"b" + gn + "_" + std::to_string(k - 1) + ".Y\"/>";
      x += "</block>";
    }
  }
  return x + "</blocks></chart>";
}

std::shared_ptr<const CompiledChart> compile_ok(const std::string& xml) {
  Diagnostics d;
  auto c = compile_xml(xml, d);
  INFO(diag_text(d));
  REQUIRE(c);
  return c;
}

Target target_from(const std::string& text) {
  std::string why;
  auto t = parse_target(text, "t.target", &why);
  INFO(why);
  REQUIRE(t);
  return *t;
}

}  // namespace

TEST_CASE("timing: 50 ADD blocks at 1 ms on the default target add 30 %", "[timing]") {
  const auto c = compile_ok(chart_xml({{"1ms", 50}}));
  const auto r = analyse_timing(*c, default_target());
  REQUIRE(r.groups.size() == 1);
  CHECK(r.groups[0].blocks == 50);
  CHECK(r.groups[0].cost_s == Approx(300e-6));  // 50 x 6 µs
  CHECK(r.groups[0].load == Approx(0.30));
  CHECK(r.groups[0].finish_s == Approx(300e-6));
  CHECK(r.total_load == Approx(0.30));
  CHECK(r.hardware_times == std::vector<std::int64_t>{1'000'000});
  CHECK(r.budget == 9);
  CHECK(r.flags.empty());
}

TEST_CASE("timing: the rule of thumb is linear: 100 at 2 ms and 800 at 16 ms add 30 % too", "[timing]") {
  for (const auto& [ts, n] : {std::pair{"2ms", 100}, std::pair{"16ms", 800}}) {
    const auto r = analyse_timing(*compile_ok(chart_xml({{ts, n}})), default_target());
    CHECK(r.total_load == Approx(0.30));
  }
}

TEST_CASE("timing: two groups add up per sampling time and overall, the slower is preempted", "[timing]") {
  // 50 at 1 ms (300 µs, 30 %), 100 at 2 ms (600 µs, 30 %), 20 more at 2 ms in group 3 (120 µs, 6 %).
  const auto c = compile_ok(chart_xml({{"1ms", 50}, {"2ms", 100}, {"2ms", 20}}));
  const auto r = analyse_timing(*c, default_target());
  REQUIRE(r.groups.size() == 3);
  CHECK(r.groups[1].load == Approx(0.30));
  CHECK(r.groups[2].load == Approx(0.06));
  REQUIRE(r.rates.size() == 2);
  CHECK(r.rates[0].sampling_ns == 1'000'000);
  CHECK(r.rates[0].load == Approx(0.30));
  CHECK(r.rates[1].sampling_ns == 2'000'000);
  CHECK(r.rates[1].groups == 2);
  CHECK(r.rates[1].blocks == 120);
  CHECK(r.rates[1].load == Approx(0.36));
  CHECK(r.total_load == Approx(0.66));
  // Group 2: 600 µs own, one 300 µs preemption by the 1 ms group: done at 900 µs.
  CHECK(r.groups[1].finish_s == Approx(900e-6));
  // Group 3 waits for group 2 as well: 720 µs own work -> 720 + 300 = 1020 -> + a second 300 = 1320 µs.
  CHECK(r.groups[2].finish_s == Approx(1320e-6));
  CHECK(r.hardware_times.size() == 2);
  CHECK(r.flags.empty());
}

TEST_CASE("timing: past 100 % a group cannot finish and both are flagged", "[timing]") {
  const auto c = compile_ok(chart_xml({{"1ms", 200}}));  // 1200 µs per 1 ms
  const auto r = analyse_timing(*c, default_target());
  CHECK(r.total_load == Approx(1.20));
  CHECK(r.groups[0].misses);
  REQUIRE(r.flags.size() == 2);
  CHECK_THAT(r.flags[0], Catch::Contains("group 1 (1 ms) cannot finish within its sampling time"));
  CHECK_THAT(r.flags[1], Catch::Contains("total load 120.0 % passes 100 %"));
  const std::string text = format_timing(*c, default_target(), r);
  CHECK_THAT(text, Catch::Contains("FLAG: total load 120.0 % passes 100 %"));
  CHECK_THAT(text, Catch::Contains("OVER"));
}

TEST_CASE("timing: a slow group misses although the total stays under 100 %", "[timing]") {
  // 1 ms: 150 blocks = 900 µs (90 %); 4 ms: 50 blocks = 300 µs (7.5 %). The 4 ms group gets the
  // 100 µs left in each ms: done after 3 ms, within its 4 ms.
  const auto c = compile_ok(chart_xml({{"1ms", 150}, {"4ms", 50}}));
  const auto r = analyse_timing(*c, default_target());
  CHECK(r.total_load == Approx(0.975));
  CHECK(r.groups[1].finish_s == Approx(3.0e-3));
  CHECK_FALSE(r.groups[1].misses);
  CHECK(r.flags.empty());
  // 1 ms: 100 blocks = 600 µs (60 %); 1.5 ms: 85 blocks = 510 µs (34 %): 94 % in all, yet the 1.5 ms group
  // is preempted twice (510 + 2 x 600 = 1710 µs) and misses its sampling time.
  const auto c2 = compile_ok(chart_xml({{"1ms", 100}, {"1500us", 85}}));
  const auto r2 = analyse_timing(*c2, default_target());
  CHECK(r2.total_load == Approx(0.94));
  CHECK(r2.groups[1].misses);
  CHECK(r2.groups[1].finish_s == Approx(1710e-6));
  REQUIRE(r2.flags.size() == 1);
  CHECK_THAT(r2.flags[0], Catch::StartsWith("group 2 (1.5 ms) cannot finish within its sampling time"));
}

TEST_CASE("timing: the count of hardware sampling times against the target's budget", "[timing]") {
  const Target t = target_from("name small\nhardware_sampling_times 4\nkept_free 2\n");
  CHECK(t.sampling_time_budget() == 2);
  // 1, 2 and 4 ms are hardware sampling times; 8 and 16 ms are software ones (multiples of 8 ms).
  const auto c = compile_ok(chart_xml({{"1ms", 1}, {"2ms", 1}, {"4ms", 1}, {"8ms", 1}, {"16ms", 1}}));
  const auto r = analyse_timing(*c, t);
  CHECK(r.hardware_times == std::vector<std::int64_t>{1'000'000, 2'000'000, 4'000'000});
  REQUIRE(r.flags.size() == 1);
  CHECK(r.flags[0] == "3 distinct hardware sampling times used; the target leaves 2 (4 minus 2 kept free)");
  const auto ok = analyse_timing(*compile_ok(chart_xml({{"1ms", 1}, {"2ms", 1}, {"8ms", 1}})), t);
  CHECK(ok.flags.empty());
}

TEST_CASE("timing: a measured table: per-type costs, a default, the drive's base load", "[timing]") {
  const Target t = target_from(
      "# measured\nname bench CU\nestimate no\ndefault 10us\nblock ADD 2us\nbase_load 25%\n");
  CHECK_FALSE(t.estimate);
  const auto c = compile_ok(chart_xml({{"1ms", 10, 5}}));  // 10 x 2 + 5 x 10 = 70 µs
  const auto r = analyse_timing(*c, t);
  CHECK(r.groups[0].cost_s == Approx(70e-6));
  CHECK(r.chart_load == Approx(0.07));
  CHECK(r.total_load == Approx(0.32));
  CHECK(r.groups[0].finish_s == Approx(70e-6 / 0.75));  // the drive takes a quarter of the CPU
  REQUIRE(r.types.size() == 2);
  CHECK(r.types[0].type == "ADD");
  CHECK(r.types[0].blocks == 10);
  CHECK(r.types[1].type == "SUB");
  CHECK(r.types[1].cost_s == Approx(10e-6));
}

TEST_CASE("timing: groups faster than the target allows, or off its basic clock, are flagged", "[timing]") {
  const auto c = compile_ok(chart_xml({{"500us", 1}, {"1125us", 1}}));
  const auto r = analyse_timing(*c, default_target());
  REQUIRE(r.flags.size() == 2);
  CHECK(r.flags[0] == "group 1 (500 µs) is faster than the 1 ms free blocks run at on this target");
  CHECK(r.flags[1] == "group 2 (1.125 ms) is not a multiple of the target's basic clock 250 µs");
}

TEST_CASE("timing: the shipped target file is the built-in default", "[timing]") {
  std::string why;
  auto t = load_target(source_dir() + "/charts/targets/cu320-2.target", &why);
  INFO(why);
  REQUIRE(t);
  Target d = default_target();
  d.source = t->source;
  CHECK(*t == d);
  CHECK(t->default_cost_s == Approx(6e-6));
}

TEST_CASE("timing: target file errors name the line", "[timing]") {
  std::string why;
  CHECK_FALSE(parse_target("name x\nblok ADD 2us\n", "a.target", &why));
  CHECK_THAT(why, Catch::StartsWith("a.target:2: unknown key 'blok'"));
  CHECK_FALSE(parse_target("name x\nblock ADD 2\n", "a.target", &why));
  CHECK(why == "a.target:2: block ADD: '2' has no unit; write a time such as 6us");
  CHECK_FALSE(parse_target("name x\nblock ADD 2us\nblock ADD 3us\n", "a.target", &why));
  CHECK(why == "a.target:3: block ADD is listed twice");
  CHECK_FALSE(parse_target("default 2us\n", "a.target", &why));
  CHECK(why == "a.target: no 'name' line");
  CHECK_FALSE(parse_target("name x\nhardware_sampling_times -1\n", "a.target", &why));
  CHECK_THAT(why, Catch::StartsWith("a.target:2: hardware_sampling_times:"));
}

TEST_CASE("timing --host: the probed and copied charts compute what the chart computes", "[timing]") {
  Diagnostics d;
  const auto c = compile_file(source_dir() + "/charts/experiments/ideal_bench.xml", {}, d);
  INFO(diag_text(d));
  REQUIRE(c);
  std::vector<std::shared_ptr<const CompiledChart>> copies{with_group_probes(*c), with_block_copies(*c, "INT", 3),
                                                           with_block_copies(*c, "LIM", 2)};
  std::size_t ints = 0;
  for (const auto& b : c->blocks) ints += b.type->name == "INT";
  CHECK(ints >= 2);
  CHECK(copies[1]->blocks.size() == c->blocks.size() + 3 * ints);
  CHECK(copies[0]->blocks.size() == c->blocks.size() + 3 * c->groups.size());
  Context ref(c);
  ref.run_ticks(16000);
  for (const auto& k : copies) {
    Context ctx(k);
    ctx.run_ticks(16000);
    for (const auto& n : c->signal_names()) {
      INFO(n);
      CHECK(ctx.read(c->find_signal(n)->slot) == ref.read(c->find_signal(n)->slot));
    }
  }
  const auto h = measure_host(c, {.ticks = 200, .repeats = 1, .copies = 1});
  CHECK(h.groups.size() == c->groups.size());
  REQUIRE_FALSE(h.types.empty());
  std::size_t blocks = 0;
  for (const auto& t : h.types) blocks += t.blocks;
  CHECK(blocks == c->blocks.size());
}

TEST_CASE("timing: the command prints the table and flags, --check exits 1 on a flag", "[timing][cli]") {
  auto r = run_fbchart("timing charts/experiments/ideal_bench.xml");
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::StartsWith("timing of chart 'ideal_bench' on target 'CU320-2 (DCC rule of thumb)' (built-in)"));
  CHECK_THAT(r.out, Catch::Contains("FLAG: group 1 (125 µs) is faster than the 1 ms free blocks run at on this target"));
  r = run_fbchart("timing --check charts/experiments/ideal_bench.xml");
  CHECK(r.exit_code == 1);
  r = run_fbchart("timing --check --target charts/targets/cu320-2.target charts/deml/deml.xml");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("ok: every group finishes"));
  r = run_fbchart("timing --target no/such.target charts/deml/deml.xml");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("cannot read target file no/such.target"));
  r = run_fbchart("timing --host --host-ticks 80 --host-repeats 1 charts/deml/deml.xml");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("host figures (this machine"));
  CHECK_THAT(r.out, Catch::Contains("per block type, per execution:"));
}
