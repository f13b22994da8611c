// The drive/plant set as a whole: interface data complete, and no output ever
// NaN or INF whatever arrives on the inputs (a wired input is not range-checked).
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "engine/registry.hpp"
#include "tests/support/block_harness.hpp"

using fbc::BlockType;
using fbc::DataType;
using fbc::PinDir;
using fbc::testing::BlockHarness;

namespace {

std::vector<const BlockType*> drive_set() {
  std::vector<const BlockType*> v;
  for (const BlockType* t : fbc::BlockRegistry::global().all())
    if (t->family == "drive" || t->family == "plant") v.push_back(t);
  return v;
}

}  // namespace

TEST_CASE("the drive/plant set: registered, simulation-only plant blocks with documented pins", "[drive][registry]") {
  std::set<std::string_view> names;
  for (const BlockType* t : drive_set()) names.insert(t->name);
  for (const char* n : {"S120_SERVO", "S120_INDUCTION", "MECH_RIGID", "MECH_2MASS", "LOAD_FLYWHEEL",
                        "LOAD_PENDULUM", "ENCODER"}) {
    INFO(n);
    CHECK(names.count(n) == 1);
  }
  for (const BlockType* t : drive_set()) {
    INFO(std::string(t->name));
    CHECK(!t->dcc_standard);
    CHECK(t->plant);
    CHECK(!t->summary.empty());
    CHECK(t->algorithm.find("docs/plant.md") != std::string_view::npos);
    std::set<std::string_view> pins;
    for (const auto& p : t->pins) {
      INFO(std::string(p.name));
      CHECK(pins.insert(p.name).second);
      CHECK(!p.doc.empty());
      if (p.dir == PinDir::In) {
        CHECK(p.init >= std::max(p.min, fbc::type_min(p.type)));
        CHECK(p.init <= std::min(p.max, fbc::type_max(p.type)));
      }
    }
  }
}

TEST_CASE("no drive/plant output is ever NaN or INF", "[drive][registry]") {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> extremes = {nan, inf, -inf, 3.4e38, -3.4e38, 1e300, -1e300, 0.0, 1e-45, -1.0};
  for (const BlockType* t : drive_set()) {
    for (double v : extremes) {
      for (int binaries = 0; binaries < 2; ++binaries) {
        BlockHarness b(t->name, 125e-6);
        b.step(2);
        for (const auto& p : t->pins) {
          if (p.dir != PinDir::In) continue;
          if (p.type == DataType::BOOL) b.set(p.name, binaries);
          if (p.type == DataType::REAL || p.type == DataType::LREAL) b.set(p.name, v);
          if ((p.type == DataType::INT || p.type == DataType::DINT) && std::isfinite(v))
            b.set(p.name, v > 0 ? fbc::type_max(p.type) : v < 0 ? fbc::type_min(p.type) : 0.0);
        }
        b.step(3);
        b.set(t->pins.front().name, 0);  // and back to a sane value on the first input
        b.step(2);
        for (const auto& p : t->pins) {
          if (p.dir != PinDir::Out) continue;
          INFO(std::string(t->name) << "." << p.name << " with every input " << v << ", binaries " << binaries);
          CHECK(std::isfinite(b.get(p.name)));
        }
      }
    }
  }
}
