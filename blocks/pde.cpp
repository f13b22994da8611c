// PDE: on delay (the algorithm is in pde.hpp).
#include "blocks/pde.hpp"

namespace fbc::blocks::pde {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "PDE",
    .family = "timer",
    .summary = "On delay: Q follows I = 1 after T, I = 0 at once",
    .algorithm = "Q = 1 once I has been 1 without interruption for T, i.e. in the cycle N = ⌈T/TA⌉ cycles after "
                 "the one in which I became 1 (T = 0: at once); Q = 0 in the cycle I falls. T is rounded up to "
                 "whole cycles of TA.",
    .pins = {in("I", DataType::BOOL, 0, "", "input"), time_pin("delay time"),
             out("Q", DataType::BOOL, "", "delayed input")},
    .native = {{step_with<State, step>, "blocks/pde.hpp",
                "fbc::step_with<fbc::blocks::pde::State, fbc::blocks::pde::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::pde
