// PDE: on delay.
#include "blocks/timer.hpp"

namespace fbc::blocks {
namespace {

enum : int { I, T, Q };

struct State {
  std::int32_t on;  // cycles I has been 1, this one included
};

void reset(BlockIo&, State& s) { s.on = 0; }

void step(BlockIo& io, State& s) {
  s.on = io.boolean(I) ? count_up(s.on) : 0;
  io.set_bool(Q, s.on > cycles(io.real(T), io.ta()));
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "PDE",
    .family = "timer",
    .summary = "On delay: Q follows I = 1 after T, I = 0 at once",
    .algorithm = "Q = 1 once I has been 1 without interruption for T, i.e. in the cycle N = ⌈T/TA⌉ cycles after "
                 "the one in which I became 1 (T = 0: at once); Q = 0 in the cycle I falls. T is rounded up to "
                 "whole cycles of TA.",
    .pins = {in("I", DataType::BOOL, 0, "", "input"), time_pin("delay time"),
             out("Q", DataType::BOOL, "", "delayed input")},
})};

}  // namespace
}  // namespace fbc::blocks
