#include "tests/blocks/conversion_table.hpp"

using fbc::testing::BlockHarness;

TEST_CASE("R_D truncates toward 0 and saturates with QF at the float32 edges", "[blocks][R_D]") {
  BlockHarness b("R_D", 0.001);
  check_conversions(b, {{-1234567.8, -1234567, 0},
                        {2147483520.0, 2147483520.0, 0},  // largest float32 below 2^31
                        {2147483648.0, 2147483647, 1},    // 2^31 itself is beyond DINT
                        {-2147483648.0, -2147483648.0, 0},
                        {-3e9, -2147483648.0, 1},
                        {2147483647.0, 2147483647, 1}});  // rounds to 2^31 as float32
}
