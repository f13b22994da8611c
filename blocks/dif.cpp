// DIF: differentiator (the algorithm is in dif.hpp).
#include "blocks/dif.hpp"

namespace fbc::blocks::dif {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "DIF",
    .family = "closed-loop",
    .summary = "Differentiator: Y = TD · dX/dt",
    .algorithm = "Y(n) = (X(n) - X(n-1))·TD/TA in REAL, TD limited to TD >= 0. X(-1) = 0 after reset, so a "
                 "non-zero X in the first cycle gives one pulse.",
    .confirmed_by = "SINAMICS S110 Function Manual 06/2012 (6SL3097-4AB10-0BP4), free function block DIF, 7.3.8.24: "
                    "connectors and algorithm",
    .pins = {in("X", DataType::REAL, 0, "", "input"),
             time_in("TD", 1000, "derivative action time, TD >= 0"),
             out("Y", DataType::REAL, "", "output, TD times the rate of change of X").unit_derivative("X", "TD")},
    .states = {{"x", offsetof(State, x)}},
    .native = {{step_with<State, step>, "blocks/dif.hpp",
                "fbc::step_with<fbc::blocks::dif::State, fbc::blocks::dif::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::dif
