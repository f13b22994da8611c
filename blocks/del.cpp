// DEL: dead time of N cycles (the algorithm is in del.hpp).
#include "blocks/del.hpp"

namespace fbc::blocks::del {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "DEL",
    .family = "closed-loop",
    .summary = "Dead time: Y(n) = X(n - N)",
    .algorithm = "Y(n) = X(n - N), N in cycles of TA (dead time N·TA s), 0 <= N <= 128 (N is clamped); N = 0 "
                 "passes X through. The inputs before reset count as 0. Assumption (no public text): the "
                 "connector N and its maximum.",
    .pins = {in("X", DataType::REAL, 0, "", "input"),
             in("N", DataType::INT, 1, "", "dead time in cycles of TA").range(0, kMaxCycles),
             out("Y", DataType::REAL, "", "delayed input").unit_as("X")},
    .states = {{"buf", offsetof(State, buf), DataType::REAL, kMaxCycles + 1}},
    .native = {{step_with<State, step>, "blocks/del.hpp",
                "fbc::step_with<fbc::blocks::del::State, fbc::blocks::del::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::del
