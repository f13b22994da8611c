// PT2: second-order lag with damping (the algorithm is in pt2.hpp).
#include "blocks/pt2.hpp"

namespace fbc::blocks::pt2 {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "PT2",
    .family = "closed-loop",
    .summary = "Second-order lag: Y = X / (T²s² + 2DTs + 1)",
    .algorithm =
        "Continuous form T²·Y'' + 2·D·T·Y' + Y = X, gain 1. Discrete (semi-implicit Euler, V = T·Y'): "
        "V(n) = V(n-1) + (TA/T)·(X(n) - Y(n-1) - 2·D·V(n-1)); Y(n) = Y(n-1) + (TA/T)·V(n), in REAL. "
        "D is limited to 0 <= D <= 1e6 and T to T >= TA·max(1, 2·D), where the discrete form is stable; "
        "D = 0 oscillates undamped. S = 1 sets Y = SV and V = 0. Y(-1) = V(-1) = 0 after reset. Assumption "
        "(no public text for a DCC PT2): the connectors T, D and the discrete form.",
    .pins = {in("X", DataType::REAL, 0, "", "input"),
             time_in("T", 0, "time constant 1/ω0, limited to T >= TA·max(1, 2·D)"),
             in("D", DataType::REAL, 1, "", "damping ratio, 1 = critically damped").range(0, kDMax),
             in("SV", DataType::REAL, 0, "", "setting value"),
             in("S", DataType::BOOL, 0, "", "set: 1 sets Y = SV"), out("Y", DataType::REAL, "", "output").unit_as("X SV")},
    .states = {{"y", offsetof(State, y)}, {"v", offsetof(State, v)}},
    .native = {{step_with<State, step>, "blocks/pt2.hpp",
                "fbc::step_with<fbc::blocks::pt2::State, fbc::blocks::pt2::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::pt2
