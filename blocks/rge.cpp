// RGE: ramp-function generator.
#include <algorithm>
#include <limits>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { X, TU, TD, SV, S, Y, QE };

struct State {
  float y;
};

void reset(BlockIo&, State& s) { s.y = 0.0f; }

// Largest change per cycle for a ramp time t (for a change of 1.0); t = 0: no ramp.
float max_step(float ta, float t) { return t > 0.0f ? ta / t : std::numeric_limits<float>::infinity(); }

void step(BlockIo& io, State& s) {
  const float x = io.real(X);
  float y = s.y;
  if (io.boolean(S)) {
    y = io.real(SV);
  } else if (x != y) {
    const bool rising = x > y;
    // Ramp-up moves Y away from 0, ramp-down towards 0 (and only as far as 0 per cycle).
    const bool up = rising ? y >= 0.0f : y <= 0.0f;
    const float step = max_step(io.ta(), io.real(up ? TU : TD));
    float target = x;
    if (!up) target = rising ? std::min(x, 0.0f) : std::max(x, 0.0f);
    y = rising ? std::min(target, y + step) : std::max(target, y - step);
  }
  s.y = finite(y);
  io.set_real(Y, s.y);
  io.set_bool(QE, s.y == x);
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "RGE",
    .family = "closed-loop",
    .summary = "Ramp-function generator: Y follows X with limited rate of change",
    .algorithm =
        "Y approaches X by at most TA/TU per cycle while |Y| grows (ramp-up) and by at most TA/TD per cycle "
        "while |Y| falls (ramp-down): TU and TD are the times for a change of 1.0. A ramp through 0 ramps down "
        "to 0 and then up. TU = 0 (TD = 0) means no ramp-up (ramp-down) limit. QE = 1 while Y = X. S = 1 sets "
        "Y = SV. In REAL (float32): a step smaller than half a float32 step of Y is lost, as on the converter. "
        "Y(-1) = 0 after reset. Assumption (no public text): the connectors, the reference change 1.0 of the "
        "ramp times, and up/down meaning away from/towards 0.",
    .pins = {in("X", DataType::REAL, 0, "", "input (target)"),
             in("TU", DataType::REAL, 0, "s", "ramp-up time for a change of 1.0, 0 = no limit").range(0, kRealMax),
             in("TD", DataType::REAL, 0, "s", "ramp-down time for a change of 1.0, 0 = no limit")
                 .range(0, kRealMax),
             in("SV", DataType::REAL, 0, "", "setting value"),
             in("S", DataType::BOOL, 0, "", "set: 1 sets Y = SV"), out("Y", DataType::REAL, "", "output"),
             out("QE", DataType::BOOL, "", "Y has reached X")},
    .states = {{"y", offsetof(State, y)}},
})};

}  // namespace
}  // namespace fbc::blocks
