// Table-driven check of a conversion block: for each row {X, Y, QF}, stepping
// with X gives Y and QF.
#pragma once

#include <catch2/catch.hpp>
#include <initializer_list>

#include "tests/support/block_harness.hpp"

namespace fbc::testing {

struct ConversionRow {
  double x, y, qf;
};

inline void check_conversions(BlockHarness& b, std::initializer_list<ConversionRow> rows) {
  for (const auto& r : rows) {
    b.set("X", r.x);
    b.step();
    INFO(b.type().name << ": X = " << r.x);
    CHECK(b.get("Y") == r.y);
    CHECK(b.get("QF") == r.qf);
  }
}

}  // namespace fbc::testing
