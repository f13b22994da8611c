// PDF: off delay, pulse extension (the algorithm is in pdf.hpp).
#include "blocks/pdf.hpp"

namespace fbc::blocks::pdf {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "PDF",
    .family = "timer",
    .summary = "Off delay: Q follows I = 1 at once, I = 0 after T",
    .algorithm = "Q = 1 while I = 1 and for T after I falls: Q = 0 in the cycle N = ⌈T/TA⌉ cycles after the one "
                 "in which I became 0 (T = 0: at once). T is rounded up to whole cycles of TA. Q = 0 after "
                 "reset.",
    .pins = {in("I", DataType::BOOL, 0, "", "input"), time_pin("off-delay (extension) time"),
             out("Q", DataType::BOOL, "", "extended input")},
    .native = {{step_with<State, step>, "blocks/pdf.hpp",
                "fbc::step_with<fbc::blocks::pdf::State, fbc::blocks::pdf::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::pdf
