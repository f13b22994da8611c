// RGE: ramp-function generator (the algorithm is in rge.hpp).
#include "blocks/rge.hpp"

namespace fbc::blocks::rge {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "RGE",
    .family = "closed-loop",
    .summary = "Ramp-function generator: Y follows X with limited rate of change",
    .algorithm =
        "Y approaches X by at most TA/TU per cycle while |Y| grows (ramp-up) and by at most TA/TD per cycle "
        "while |Y| falls (ramp-down): TU and TD are the times for a change of 1.0. A ramp through 0 ramps down "
        "to 0 and then up. TU = 0 (TD = 0) means no ramp-up (ramp-down) limit, and so does a negative value fed "
        "through a signal (a constant is range-checked at load). QE = 1 while Y = X. S = 1 sets "
        "Y = SV. In REAL (float32): a step smaller than half a float32 step of Y is lost, as on the converter. "
        "Y(-1) = 0 after reset. Assumption (no public text): the connectors, the reference change 1.0 of the "
        "ramp times, and up/down meaning away from/towards 0.",
    .pins = {in("X", DataType::REAL, 0, "", "input (target)"),
             time_in("TU", 0, "ramp-up time for a change of 1.0, 0 = no limit"),
             time_in("TD", 0, "ramp-down time for a change of 1.0, 0 = no limit"),
             in("SV", DataType::REAL, 0, "", "setting value"),
             in("S", DataType::BOOL, 0, "", "set: 1 sets Y = SV"), out("Y", DataType::REAL, "", "output").unit_as("X SV"),
             out("QE", DataType::BOOL, "", "Y has reached X")},
    .states = {{"y", offsetof(State, y)}},
    .native = {{step_with<State, step>, "blocks/rge.hpp",
                "fbc::step_with<fbc::blocks::rge::State, fbc::blocks::rge::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::rge
