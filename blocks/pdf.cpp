// PDF: off delay (pulse extension).
#include "blocks/timer.hpp"

namespace fbc::blocks {
namespace {

enum : int { I, T, Q };

struct State {
  std::int32_t off;  // cycles I has been 0, this one included
};

// Starts as if I had been 0 for ever: Q = 0.
void reset(BlockIo&, State& s) { s.off = kCycleCountMax; }

void step(BlockIo& io, State& s) {
  s.off = io.boolean(I) ? 0 : count_up(s.off);
  io.set_bool(Q, s.off <= cycles(io.real(T), io.ta()));
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "PDF",
    .family = "timer",
    .summary = "Off delay: Q follows I = 1 at once, I = 0 after T",
    .algorithm = "Q = 1 while I = 1 and for T after I falls: Q = 0 in the cycle N = ⌈T/TA⌉ cycles after the one "
                 "in which I became 0 (T = 0: at once). T is rounded up to whole cycles of TA. Q = 0 after "
                 "reset.",
    .pins = {in("I", DataType::BOOL, 0, "", "input"), time_pin("off-delay (extension) time"),
             out("Q", DataType::BOOL, "", "extended input")},
})};

}  // namespace
}  // namespace fbc::blocks
