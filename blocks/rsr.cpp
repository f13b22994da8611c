// RSR: RS flip-flop, reset dominant (the algorithm is in rsr.hpp).
#include "blocks/rsr.hpp"

namespace fbc::blocks::rsr {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "RSR",
    .family = "logic",
    .summary = "RS flip-flop, reset dominant",
    .algorithm = "R = 1: Q = 0; else S = 1: Q = 1; else Q holds. QN = NOT Q. Q = 0 after reset.",
    .pins = {in("S", DataType::BOOL, 0, "", "set"), in("R", DataType::BOOL, 0, "", "reset (dominant)"),
             out("Q", DataType::BOOL, "", "output"), out("QN", DataType::BOOL, "", "inverted output", 1)},
    .native = {{step_with<State, step>, "blocks/rsr.hpp",
                "fbc::step_with<fbc::blocks::rsr::State, fbc::blocks::rsr::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::rsr
