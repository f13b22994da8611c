// DFR: D flip-flop, reset dominant (the algorithm is in dfr.hpp).
#include "blocks/dfr.hpp"

namespace fbc::blocks::dfr {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "DFR",
    .family = "logic",
    .summary = "D flip-flop, reset dominant: Q takes D on a rising edge of I",
    .algorithm = "R = 1: Q = 0; else S = 1: Q = 1; else on a rising edge of I (0 in the previous cycle, 1 now) "
                 "Q = D; otherwise Q holds. QN = NOT Q. Q = 0 and I(-1) = 0 after reset, so I = 1 in the first "
                 "cycle is an edge. Assumption: the connector names and order (I, D, S, R) follow the SINAMICS "
                 "free function block DFR as we recall it; no public text was found.",
    .pins = {in("I", DataType::BOOL, 0, "", "clock: D is stored on its rising edge"),
             in("D", DataType::BOOL, 0, "", "data input"), in("S", DataType::BOOL, 0, "", "set"),
             in("R", DataType::BOOL, 0, "", "reset (dominant)"), out("Q", DataType::BOOL, "", "output"),
             out("QN", DataType::BOOL, "", "inverted output", 1)},
    .native = {{step_with<State, step>, "blocks/dfr.hpp",
                "fbc::step_with<fbc::blocks::dfr::State, fbc::blocks::dfr::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::dfr
