// Specialised steps (BlockType::specialize): a block whose unused inputs hold
// their identity literal runs a shorter step, which must give the same bits as
// the full one on every input, −0, overflow and subnormals included.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>

#include "engine/context.hpp"
#include "engine/registry.hpp"
#include "tests/support/chart_fixture.hpp"
#include "tests/support/float_bits.hpp"

using namespace fbc;
using namespace fbc::testing;

namespace {

// "fixed": X3 and X4 unset (literal defaults); "params": the same values through parameters,
// which can change at run time, so the full step runs.
std::string chart(bool fixed) {
  const std::string x34_add = fixed ? "" : R"(<pin name="X3" param="zero"/><pin name="X4" param="zero"/>)";
  const std::string x34_mul = fixed ? "" : R"(<pin name="X3" param="one"/><pin name="X4" param="one"/>)";
  return R"(<chart name="spec" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters><param name="zero" value="0"/><param name="one" value="1"/></parameters>
  <interface><input name="u"/><input name="v"/></interface>
  <blocks>
    <block type="ADD" name="a"><pin name="X1" input="u"/><pin name="X2" input="v"/>)" +
         x34_add + R"(</block>
    <block type="MUL" name="m"><pin name="X1" input="u"/><pin name="X2" input="v"/>)" +
         x34_mul + R"(</block>
  </blocks>
</chart>)";
}


BlockFn chosen(const CompiledChart& c, const char* block) {
  for (const auto& b : c.blocks)
    if (b.name == block) {
      std::vector<double> values(b.type->pins.size(), 0.0);
      for (const auto& iv : c.initial)
        for (std::size_t k = 0; k < values.size(); ++k)
          if (iv.slot == c.pin_slot(b, static_cast<int>(k))) values[k] = iv.value;
      return b.type->specialize(FixedInputs(c.pin_fixed.data() + b.pin_begin, values.data()));
    }
  FAIL("no block " << block);
  return nullptr;
}

// Both contexts one tick on with inputs u and v.
void step_both(Context& a, Context& b, float u, float v) {
  for (Context* ctx : {&a, &b}) {
    ctx->write(ctx->chart().inputs[0].slot, u);
    ctx->write(ctx->chart().inputs[1].slot, v);
    ctx->step();
  }
}

}  // namespace

TEST_CASE("ADD and MUL with X3, X4 at their identity run a two-input step with the same bits", "[engine][blocks]") {
  const auto fixed = must_compile(chart(true)), full = must_compile(chart(false));
  CHECK(chosen(*fixed, "a") != nullptr);  // the literals 0 and 1 are fixed: the short step is chosen
  CHECK(chosen(*fixed, "m") != nullptr);
  CHECK(chosen(*full, "a") == nullptr);  // parameters are not: the full step runs
  CHECK(chosen(*full, "m") == nullptr);

  const float big = std::numeric_limits<float>::max(), tiny = std::numeric_limits<float>::denorm_min();
  const std::vector<float> xs = {0.0f, -0.0f, 1.0f, -1.0f, 0.1f, -3.5f, 1e-30f, tiny, -tiny, big, -big, 3e38f,
                                 1e20f, -1e20f, 7.0f};
  Context cf(fixed), cu(full);
  const auto& in = fixed->inputs;
  REQUIRE(in.size() == 2);
  for (float u : xs)
    for (float v : xs) {
      step_both(cf, cu, u, v);
      INFO(u << " and " << v);
      for (const char* y : {"a.Y", "m.Y"})
        CHECK(real_bits(cf.read(fixed->find_signal(y)->slot)) == real_bits(cu.read(full->find_signal(y)->slot)));
    }
  // −0 + −0 is +0 after DCC's four-input sum (X3 = X4 = +0), not −0
  cf.write(fixed->inputs[0].slot, -0.0);
  cf.write(fixed->inputs[1].slot, -0.0);
  cf.step();
  CHECK(real_bits(cf.read(fixed->find_signal("a.Y")->slot)) == 0u);
}

TEST_CASE("MAS and MIS with X3, X4 at their defaults run a two-input step with the same bits, NaN and INF too",
          "[engine][blocks]") {
  constexpr float big = std::numeric_limits<float>::max();
  const auto chart_of = [](bool fixed) {
    const std::string mas = fixed ? "" : R"(<pin name="X3" param="lo"/><pin name="X4" param="lo"/>)";
    const std::string mis = fixed ? "" : R"(<pin name="X3" param="hi"/><pin name="X4" param="hi"/>)";
    return must_compile(R"(<chart name="sel" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters><param name="lo" value="-3.4028234663852886e38"/><param name="hi" value="3.4028234663852886e38"/></parameters>
  <interface><input name="u"/><input name="v"/></interface>
  <blocks>
    <block type="MAS" name="mx"><pin name="X1" input="u"/><pin name="X2" input="v"/>)" + mas + R"(</block>
    <block type="MIS" name="mn"><pin name="X1" input="u"/><pin name="X2" input="v"/>)" + mis + R"(</block>
  </blocks>
</chart>)");
  };
  const auto fixed = chart_of(true), full = chart_of(false);
  CHECK(chosen(*fixed, "mx") != nullptr);
  CHECK(chosen(*fixed, "mn") != nullptr);
  CHECK(chosen(*full, "mx") == nullptr);
  CHECK(chosen(*full, "mn") == nullptr);
  const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
  const std::vector<float> xs = {0.0f, -0.0f, 1.0f, -1.0f, -3.5f, 1e-40f, big, -big, inf, -inf, nan, -nan, 7.0f};
  Context cf(fixed), cu(full);
  std::size_t specials = 0;
  for (float u : xs)
    for (float v : xs) {
      step_both(cf, cu, u, v);
      INFO(u << " and " << v);
      for (const char* y : {"mx.Y", "mn.Y"}) {
        CHECK(real_bits(cf.read(fixed->find_signal(y)->slot)) == real_bits(cu.read(full->find_signal(y)->slot)));
        specials += !std::isfinite(u) || !std::isfinite(v);
      }
    }
  CHECK(specials > 0);
  // The far end wins only over -INF (MAS) and +INF (MIS), which the guard makes the far end anyway.
  cf.write(fixed->inputs[0].slot, -inf);
  cf.write(fixed->inputs[1].slot, -inf);
  cf.step();
  CHECK(cf.read(fixed->find_signal("mx.Y")->slot) == -big);
}
