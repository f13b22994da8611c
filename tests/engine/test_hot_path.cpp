// The cyclic path allocates nothing: checked by counting heap allocations
// while a shipped chart with sub-charts, two groups and a trace runs.
#include <catch2/catch.hpp>

#include "engine/compiler.hpp"
#include "engine/context.hpp"
#include "engine/native.hpp"
#include "runtime/io/trace.hpp"
#include "tests/support/alloc_counter.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;

TEST_CASE("Context::step and Trace::after_step allocate nothing", "[engine][hotpath]") {
  Diagnostics d;
  const auto c = compile_file(source_dir() + "/charts/experiments/ideal_bench.xml", {}, d);
  INFO(diag_text(d));
  REQUIRE(c);
  Context ctx(c);
  Trace trace({*c->find_signal("omega_r"), *c->find_signal("Tl")}, 8, 1000);
  const std::size_t before = allocations();
  for (int k = 0; k < 8000; ++k) {
    ctx.step();
    trace.after_step(ctx);
  }
  ctx.reset();
  ctx.run_ticks(100);
  CHECK(allocations() == before);
  CHECK(trace.rows() == 1000);
  // The counter does count: a vector's growth is seen.
  std::vector<int> v(100);
  CHECK(allocations() > before);
}

TEST_CASE("native code's groups and its loop over many ticks allocate nothing", "[engine][hotpath][native]") {
  const auto c = must_compile(file_contents(source_dir() + "/bench/deml_loop.xml"));
  Context ctx(c);
  ctx.use_native(build_native(ctx));
  REQUIRE(ctx.native());
  const std::size_t before = allocations();
  for (int k = 0; k < 400; ++k) ctx.step();
  ctx.run_ticks(40'000);
  ctx.reset();
  ctx.run_ticks(1'000);
  CHECK(allocations() == before);
  CHECK(ctx.tick() == 1'000);
}
