// MFP: pulse generator (monoflop).
#include <algorithm>

#include "blocks/timer.hpp"

namespace fbc::blocks {
namespace {

enum : int { I, T, Q };

struct State {
  std::int32_t since;  // cycles since the pulse started, this one included; 0 = no pulse
  bool i;              // I in the previous cycle
};

void reset(BlockIo&, State& s) { s = {}; }

void step(BlockIo& io, State& s) {
  const bool i = io.boolean(I);
  if (s.since > 0) s.since = count_up(s.since);
  const std::int32_t len = std::max<std::int32_t>(1, cycles(io.real(T), io.ta()));
  if (s.since > len) s.since = 0;
  if (i && !s.i && s.since == 0) s.since = 1;  // not retriggerable while the pulse runs
  s.i = i;
  io.set_bool(Q, s.since > 0);
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "MFP",
    .family = "timer",
    .summary = "Pulse generator: a rising edge of I gives a pulse of length T",
    .algorithm = "A rising edge of I (0 in the previous cycle, 1 now) sets Q = 1 for N = max(1, ⌈T/TA⌉) cycles, "
                 "whatever I does meanwhile; edges during the pulse are ignored (not retriggerable). T is "
                 "rounded up to whole cycles of TA. I(-1) = 0 after reset.",
    .pins = {in("I", DataType::BOOL, 0, "", "trigger input"), time_pin("pulse duration"),
             out("Q", DataType::BOOL, "", "pulse")},
})};

}  // namespace
}  // namespace fbc::blocks
