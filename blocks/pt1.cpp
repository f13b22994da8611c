// PT1: first-order lag (smoothing) element.
#include <algorithm>
#include <limits>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { X, T, SV, S, Y };

struct State {
  float y;
};

void reset(BlockIo&, State& s) { s.y = 0.0f; }

void step(BlockIo& io, State& s) {
  const float ta = io.ta();
  const float t = std::max(io.real(T), ta);  // T >= TA internally
  s.y = io.boolean(S) ? io.real(SV) : finite(s.y + (ta / t) * (io.real(X) - s.y));
  io.set_real(Y, s.y);
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "PT1",
    .family = "closed-loop",
    .summary = "First-order lag (smoothing element), gain 1",
    .algorithm = "Y(n) = Y(n-1) + (TA/T)·(X(n) - Y(n-1)) in REAL, T limited to T >= TA. S = 1 sets Y = SV. "
                 "Y(-1) = 0 after reset.",
    .pins = {in("X", DataType::REAL, 0, "", "input"),
             in("T", DataType::REAL, 0, "s", "smoothing time constant, limited to T >= TA")
                 .range(0, std::numeric_limits<float>::max()),
             in("SV", DataType::REAL, 0, "", "setting value"),
             in("S", DataType::BOOL, 0, "", "set: 1 sets Y = SV"),
             out("Y", DataType::REAL, "", "output")},
    .states = {{"y", offsetof(State, y)}},
})};

}  // namespace
}  // namespace fbc::blocks
