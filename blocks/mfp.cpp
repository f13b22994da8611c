// MFP: pulse generator, monoflop (the algorithm is in mfp.hpp).
#include "blocks/mfp.hpp"

namespace fbc::blocks::mfp {
namespace {

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "MFP",
    .family = "timer",
    .summary = "Pulse generator: a rising edge of I gives a pulse of length T",
    .algorithm = "A rising edge of I (0 in the previous cycle, 1 now) sets Q = 1 for N = max(1, ⌈T/TA⌉) cycles, "
                 "whatever I does meanwhile; edges during the pulse are ignored (not retriggerable). T is "
                 "rounded up to whole cycles of TA. I(-1) = 0 after reset.",
    .pins = {in("I", DataType::BOOL, 0, "", "trigger input"), time_pin("pulse duration"),
             out("Q", DataType::BOOL, "", "pulse")},
    .native = {{step_with<State, step>, "blocks/mfp.hpp",
                "fbc::step_with<fbc::blocks::mfp::State, fbc::blocks::mfp::step>"}},
})};

}  // namespace
}  // namespace fbc::blocks::mfp
