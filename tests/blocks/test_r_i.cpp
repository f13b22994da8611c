#include "tests/blocks/conversion_table.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("R_I truncates toward 0 and saturates with QF", "[blocks][R_I]") {
  BlockHarness b("R_I", 0.001);
  check_conversions(b, {{3.7, 3, 0},
                        {-3.7, -3, 0},
                        {32767.9, 32767, 0},
                        {-32768.9, -32768, 0},
                        {32768.0, 32767, 1},
                        {-32769.0, -32768, 1},
                        {1e30, 32767, 1},
                        {-3.4e38, -32768, 1},
                        {0.0, 0, 0}});
}
