// LVM: double-sided limit monitor with hysteresis (the algorithm is in lvm.hpp).
#include "blocks/lvm.hpp"

namespace fbc::blocks::lvm {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "LVM",
    .family = "comparison",
    .summary = "Limit monitor with hysteresis: is X above, within or below M ± L",
    .algorithm = "QU becomes 1 when X > M + L and 0 again when X <= M + L - HY; QL becomes 1 when X < M - L "
                 "and 0 again when X >= M - L + HY; QM = 1 while neither is set. In REAL; a negative HY counts "
                 "as 0. QU = QL = 0 after reset. Assumption (no public text): the connectors and the side of "
                 "the hysteresis band.",
    .confirmed_by = "SINAMICS S110 Function Manual 06/2012 (6SL3097-4AB10-0BP4), free function block LVM, 7.3.8.25: "
                    "connectors M, L, HY, QU, QM, QL and the monitoring with hysteresis; the name of the input X and "
                    "the exact switching points are assumed",
    .pins = {in("X", DataType::REAL, 0, "", "input"), in("M", DataType::REAL, 0, "", "mean value of the band"),
             in("L", DataType::REAL, 0, "", "half width of the band"),
             in("HY", DataType::REAL, 0, "", "hysteresis, HY >= 0").range(0, kRealMax),
             out("QU", DataType::BOOL, "", "X is above the band"),
             out("QM", DataType::BOOL, "", "X is within the band"),
             out("QL", DataType::BOOL, "", "X is below the band")},
    .native = {{step_with<State, step>, "blocks/lvm.hpp",
                "fbc::step_with<fbc::blocks::lvm::State, fbc::blocks::lvm::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::lvm
