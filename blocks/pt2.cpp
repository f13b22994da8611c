// PT2: second-order lag with damping.
#include <algorithm>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { X, T, D, SV, S, Y };
constexpr float kDMax = 1e6f;  // keeps 2·D·TA/T and the internal T limit finite

struct State {
  float y;
  float v;  // T·dY/dt
};

void reset(BlockIo&, State& s) { s = {}; }

void step(BlockIo& io, State& s) {
  const float ta = io.ta();
  const float d = std::clamp(io.real(D), 0.0f, kDMax);
  // Semi-implicit Euler is stable for TA/T <= 1 and 2·D·TA/T <= 1.
  const float t = std::max(io.real(T), ta * std::max(1.0f, 2.0f * d));
  if (io.boolean(S)) {
    s = {io.real(SV), 0.0f};
  } else {
    const float a = ta / t;
    s.v = finite(s.v + a * (finite(io.real(X) - s.y) - 2.0f * d * s.v));
    s.y = finite(s.y + a * s.v);
  }
  io.set_real(Y, s.y);
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "PT2",
    .family = "closed-loop",
    .summary = "Second-order lag: Y = X / (T²s² + 2DTs + 1)",
    .algorithm =
        "Continuous form T²·Y'' + 2·D·T·Y' + Y = X, gain 1. Discrete (semi-implicit Euler, V = T·Y'): "
        "V(n) = V(n-1) + (TA/T)·(X(n) - Y(n-1) - 2·D·V(n-1)); Y(n) = Y(n-1) + (TA/T)·V(n), in REAL. "
        "D is limited to 0 <= D <= 1e6 and T to T >= TA·max(1, 2·D), where the discrete form is stable; "
        "D = 0 oscillates undamped. S = 1 sets Y = SV and V = 0. Y(-1) = V(-1) = 0 after reset. Assumption "
        "(no public text for a DCC PT2): the connectors T, D and the discrete form.",
    .pins = {in("X", DataType::REAL, 0, "", "input"),
             in("T", DataType::REAL, 0, "s", "time constant 1/ω0, limited to T >= TA·max(1, 2·D)")
                 .range(0, kRealMax),
             in("D", DataType::REAL, 1, "", "damping ratio, 1 = critically damped").range(0, kDMax),
             in("SV", DataType::REAL, 0, "", "setting value"),
             in("S", DataType::BOOL, 0, "", "set: 1 sets Y = SV"), out("Y", DataType::REAL, "", "output")},
    .states = {{"y", offsetof(State, y)}, {"v", offsetof(State, v)}},
})};

}  // namespace
}  // namespace fbc::blocks
