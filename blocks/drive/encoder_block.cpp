// ENCODER: the shaft angle as a drive's encoder evaluation sees it.
#include "blocks/drive/encoder.hpp"
#include "blocks/drive/block_util.hpp"
#include "blocks/drive/numerics.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { PHI, P0408, P0418, P1441, OMEGA, N, OMEGA_RAW, POS, COUNT, FAULT };

struct State {
  drive::Encoder e;
  bool fault;
};

std::vector<StateVar> encoder_states() {
  std::vector<StateVar> v;
  drive::add_lreal_states(v, offsetof(State, e) + drive::Encoder::reals_offset(), drive::Encoder::kReals,
                          {"pos", "w_raw", "w"});
  return v;
}

drive::EncoderParams params(const BlockIo& io) { return {io.dint(P0408), io.dint(P0418), io.lreal(P1441)}; }

void write(BlockIo& io, const State& s) {
  drive::put_lreal(io, OMEGA, s.e.speed());
  drive::put_real(io, N, s.e.speed() * drive::kRadPerSToRpm);
  drive::put_lreal(io, OMEGA_RAW, s.e.speed_raw());
  drive::put_lreal(io, POS, s.e.position());
  // a 32-bit counter register wraps around
  io.set_dint(COUNT, static_cast<std::int32_t>(static_cast<std::uint32_t>(s.e.count() & 0xFFFFFFFF)));
  io.set_bool(FAULT, s.fault);
}

void reset(BlockIo& io, State& s) {
  s.e.reset(params(io), io.lreal(PHI));
  write(io, s);
}

void step(BlockIo& io, State& s) {
  if (!s.e.sample(params(io), io.lreal(PHI), io.ta_lreal())) s.fault = true;
  write(io, s);
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "ENCODER",
    .family = "drive",
    .summary = "Incremental encoder: quantised angle, speed from the count difference, smoothed",
    .algorithm = "counts/rev C = p0408·2^p0418; count(n) = floor(φ(n)·C/2π); POS = count·2π/C; "
                 "OMEGA_RAW = (count(n) − count(n−1))·2π/(C·TA); OMEGA = PT1(OMEGA_RAW, p1441), exact "
                 "discretisation y += (1 − e^(−TA/T))·(x − y). p0408 = 0: no quantisation (POS = φ). Sampled at "
                 "the block's TA. See docs/plant.md.",
    .pins = {in("PHI", DataType::LREAL, 0, "rad", "true shaft angle (PHI of the mechanics)"),
             in("p0408", DataType::DINT, 2048, "", "encoder pulses (signal periods) per revolution; 0 = ideal")
                 .range(0, 1 << 24),
             in("p0418", DataType::DINT, 2, "", "fine resolution, bits per signal period (2: 4 edges of a square wave, "
                                                 "11: interpolated sin/cos)")
                 .range(0, 24),
             in("p1441", DataType::LREAL, 0.001, "s", "speed smoothing time constant").range(0, 10),
             out("OMEGA", DataType::LREAL, "rad/s", "measured speed, smoothed"),
             out("N", DataType::REAL, "rpm", "measured speed, smoothed, in rpm"),
             out("OMEGA_RAW", DataType::LREAL, "rad/s", "measured speed before smoothing"),
             out("POS", DataType::LREAL, "rad", "quantised angle"),
             out("COUNT", DataType::DINT, "", "count, wrapping as a 32-bit register"),
             out("FAULT", DataType::BOOL, "", "latched: non-finite or uncountable angle")},
    .dcc_standard = false,
    .plant = true,
    .states = encoder_states(),
})};

}  // namespace
}  // namespace fbc::blocks
