#include "tests/blocks/conversion_table.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("D_I saturates at the INT range with QF", "[blocks][D_I]") {
  BlockHarness b("D_I", 0.001);
  check_conversions(b, {{40000, 32767, 1}, {-40000, -32768, 1}, {32767, 32767, 0}, {-32768, -32768, 0}, {5, 5, 0}});
}
