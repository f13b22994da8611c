// PT1: first-order lag (smoothing) element (the algorithm is in pt1.hpp).
#include "blocks/pt1.hpp"

namespace fbc::blocks::pt1 {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "PT1",
    .family = "closed-loop",
    .summary = "First-order lag (smoothing element), gain 1",
    .algorithm = "Y(n) = Y(n-1) + (TA/T)·(X(n) - Y(n-1)) in REAL, T limited to T >= TA. S = 1 sets Y = SV. "
                 "Y(-1) = 0 after reset.",
    .confirmed_by = "SINAMICS S110 Function Manual 06/2012 (6SL3097-4AB10-0BP4), free function block PT1, 7.3.8.22: "
                    "connectors and algorithm; Beschreibung der DCC-Standardbausteine, Funktionshandbuch 02/2012, 7.11 "
                    "PT1, p. 361: T is of the time type TS, the smoothing time constant in ms",
    .pins = {in("X", DataType::REAL, 0, "", "input"),
             time_in("T", 0, "smoothing time constant, limited to T >= TA"),
             in("SV", DataType::REAL, 0, "", "setting value"), in("S", DataType::BOOL, 0, "", "set: 1 sets Y = SV"),
             out("Y", DataType::REAL, "", "output").unit_as("X SV")},
    .states = {{"y", offsetof(State, y)}},
    .native = {{step_with<State, step>, "blocks/pt1.hpp",
                "fbc::step_with<fbc::blocks::pt1::State, fbc::blocks::pt1::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::pt1
