// SINE: a sinusoidal stimulus. Simulation only.
#include <cmath>
#include <numbers>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { OFFS, AMP, F, PH, T0, Y, T };

struct State {
  std::int64_t executions;
};

void reset(BlockIo&, State& s) { s.executions = 0; }

void step(BlockIo& io, State& s) {
  const double t = static_cast<double>(s.executions++) * io.ta_lreal();
  const double t0 = io.real(T0);
  const double y = t < t0 ? io.real(OFFS)
                          : io.real(OFFS) + io.real(AMP) * std::sin(2 * std::numbers::pi * io.real(F) * (t - t0) +
                                                                    io.real(PH));
  io.set_real(Y, finite_real(y));
  io.set_lreal(T, t);
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "SINE",
    .family = "stimulus",
    .summary = "Sinusoidal stimulus: Y = OFFS + AMP·sin(2π·F·(t − T0) + PH) from T0 on",
    .algorithm = "t = n·TA for the n-th execution since reset. Y = OFFS before T0, then OFFS + AMP·sin(2π·F·(t − T0) + "
                 "PH), computed in double and given as REAL.",
    .pins = {in("OFFS", DataType::REAL, 0, "", "offset"), in("AMP", DataType::REAL, 1, "", "amplitude"),
             in("F", DataType::REAL, 1, "Hz", "frequency").range(0, 1e6),
             in("PH", DataType::REAL, 0, "rad", "phase at T0"),
             in("T0", DataType::REAL, 0, "s", "start time").range(0, 1e9),
             out("Y", DataType::REAL, "", "output").unit_as("OFFS AMP"),
             out("T", DataType::LREAL, "s", "time since reset")},
    .dcc_standard = false,
})};

}  // namespace
}  // namespace fbc::blocks
