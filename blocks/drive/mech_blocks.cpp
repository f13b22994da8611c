// Block wrappers of the mechanics and the real loads (mechanics.hpp). Plant
// blocks: their outputs are their state, integrated over the cycle that ended.
//
// Pin layout shared by all four: the model's own inputs, then NSUB, OMEGA0,
// PHI0, S, W_MAX; the motion outputs OMEGA, PHI, N, ALPHA (once per side on
// the two-mass system); the model's own outputs; FAULT last.
#include <initializer_list>

#include "blocks/drive/mechanics.hpp"
#include "blocks/drive/block_util.hpp"
#include "blocks/drive/numerics.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

using drive::Guard;

// Offsets inside the common inputs and inside each set of motion outputs.
constexpr int NSUB = 0, OMEGA0 = 1, PHI0 = 2, S = 3, W_MAX = 4, kCommon = 5;
constexpr int OMEGA = 0, PHI = 1, N = 2, ALPHA = 3, kMotion = 4;

std::vector<PinSpec> cat(std::initializer_list<std::vector<PinSpec>> parts) {
  std::vector<PinSpec> v;
  for (const auto& p : parts) v.insert(v.end(), p.begin(), p.end());
  return v;
}

std::vector<PinSpec> common_inputs() {
  return {in("NSUB", DataType::DINT, 0, "",
             "RK4 substeps per TA; 0 = automatic (step <= 25 µs); raised automatically for a stiff model")
              .range(0, drive::kMaxSubsteps),
          in("OMEGA0", DataType::LREAL, 0, "rad/s", "speed at reset and while S = 1"),
          in("PHI0", DataType::LREAL, 0, "rad", "angle at reset and while S = 1"),
          in("S", DataType::BOOL, 0, "", "set: 1 sets the state to OMEGA0, PHI0 (tracking while 1)"),
          in("W_MAX", DataType::LREAL, 1e4, "rad/s", "speed bound: beyond it the speed is clamped and FAULT set")
              .range(0, 1e7)};
}

struct MotionNames {
  std::string_view omega, phi, n, alpha;
};
constexpr MotionNames kShaft{"OMEGA", "PHI", "N", "ALPHA"};
constexpr MotionNames kSide1{"OMEGA1", "PHI1", "N1", "ALPHA1"};
constexpr MotionNames kSide2{"OMEGA2", "PHI2", "N2", "ALPHA2"};

std::vector<PinSpec> motion_outputs(const MotionNames& m) {
  return {out(m.omega, DataType::LREAL, "rad/s", "speed"), out(m.phi, DataType::LREAL, "rad", "angle, not wrapped"),
          out(m.n, DataType::REAL, "rpm", "speed in rpm"),
          out(m.alpha, DataType::LREAL, "rad/s²", "mean acceleration over the last TA")};
}

PinSpec fault_output() {
  return out("FAULT", DataType::BOOL, "", "latched until reset: a non-finite input, the speed clamped at W_MAX, too stiff to integrate, or a "
             "parameter outside the model (an inertia under 1e-9 kg·m², a negative damping, stiffness, friction, "
             "mass or length, W_MAX not positive)");
}

// The substeps per TA of the last cycle and what they came from: the same inputs give the same
// count, so it is worked out again only when one changes (it was a tenth of Fig. 13's time).
// No padding: a copy of the whole struct would leave those bytes undefined, and
// a block state is compared byte for byte (the interpreter against native code).
struct SubstepCount {
  double ta = 0, lambda = 0;
  std::int32_t known = 0;  // a zeroed state knows nothing
  std::int32_t requested = 0;
  std::int32_t n = 0;
  std::int32_t unused = 0;
};
static_assert(sizeof(SubstepCount) == 2 * sizeof(double) + 4 * sizeof(std::int32_t));

// A model with its guard: the block state.
template <class Model>
struct Plant {
  Model m;
  Guard g;
  SubstepCount sub;
};

// The model's real-valued state, one name per double (BlockType::states).
template <class Model>
std::vector<StateVar> model_states(std::initializer_list<std::string_view> names) {
  std::vector<StateVar> v;
  drive::add_lreal_states(v, offsetof(Plant<Model>, m) + Model::reals_offset(), Model::kReals, names);
  return v;
}

// Writes OMEGA, PHI, N, ALPHA starting at pin index `first`.
void write_motion(BlockIo& io, int first, double w, double phi, double alpha) {
  drive::put_lreal(io, first + OMEGA, w);
  drive::put_lreal(io, first + PHI, phi);
  drive::put_real(io, first + N, w * drive::kRadPerSToRpm);
  drive::put_lreal(io, first + ALPHA, alpha);
}

int nsub(const BlockIo& io, int common, double lambda, SubstepCount& c) {
  const std::int32_t requested = io.dint(common + NSUB);
  const double ta = io.ta_lreal();
  // == is false for a NaN: never taken from the cache, as substeps() decides anew
  if (!c.known || c.requested != requested || !(c.ta == ta) || !(c.lambda == lambda))
    c = {ta, lambda, 1, requested, drive::substeps(requested, ta, lambda), 0};
  return c.n;
}

// --- MECH_RIGID and LOAD_FLYWHEEL: one model, the flywheel without Coulomb friction

// Both lay out T_M, T_L (T_EXT), J, B, [T_C, T_S], then the common inputs, the
// motion outputs, [T_F, REST], FAULT.
template <bool kCoulomb>
struct Shaft {
  static constexpr int T_M = 0, T_L = 1, J = 2, B = 3, T_C = 4, T_S = 5, C0 = kCoulomb ? 6 : 4;
  static constexpr int M0 = C0 + kCommon, T_F = M0 + kMotion, REST = T_F + 1, FAULT = kCoulomb ? REST + 1 : T_F;
  using State = Plant<drive::RigidShaft>;

  static void write(BlockIo& io, const State& s) {
    write_motion(io, M0, s.m.omega(), s.m.phi(), s.m.alpha());
    if constexpr (kCoulomb) {
      drive::put_lreal(io, T_F, s.m.friction());
      io.set_bool(REST, s.m.at_rest());
    }
    io.set_bool(FAULT, s.g.fault);
  }

  static void reset(BlockIo& io, State& s) {
    s.m.reset(io.lreal(C0 + OMEGA0), io.lreal(C0 + PHI0));
    write(io, s);
  }

  static void step(BlockIo& io, State& s) {
    if (io.boolean(C0 + S)) return reset(io, s);
    drive::RigidParams p{io.lreal(J), io.lreal(B), 0, 0};
    if constexpr (kCoulomb) {
      p.tc = io.lreal(T_C);
      p.ts = io.lreal(T_S);
    }
    s.g.w_max = io.lreal(C0 + W_MAX);
    s.m.advance(p, io.lreal(T_M) - io.lreal(T_L), io.ta_lreal(), nsub(io, C0, drive::RigidShaft::lambda(p), s.sub), s.g);
    write(io, s);
  }
};

namespace rigid {
using B = Shaft<true>;
const BlockRegistration reg{with_state<B::State, B::reset, B::step>({
    .name = "MECH_RIGID",
    .family = "plant",
    .summary = "Rigid test-bench shaft: inertia, viscous, Coulomb and static friction (stick-slip)",
    .algorithm =
        "J·dω/dt = T_M − T_L − B·ω − Tf, dφ/dt = ω. Moving: Tf = T_C·sign(ω). At rest (ω = 0) the shaft stays at "
        "rest while |T_M − T_L| <= T_S and breaks away in the direction of the torque when it exceeds T_S "
        "(T_S below T_C is taken as T_C). RK4 at NSUB substeps of TA with the torques held over TA; a zero "
        "crossing of ω inside a substep is located in closed form, the shaft stops there and the stick test "
        "decides the rest of the substep. See docs/plant.md.",
    .pins = cat({{in("T_M", DataType::LREAL, 0, "N·m", "drive torque (DUT air-gap torque, M_ACT of the drive)"),
                  in("T_L", DataType::LREAL, 0, "N·m", "load torque acting against T_M (dynamometer M_ACT)"),
                  in("J", DataType::LREAL, 0.0112, "kg·m²", "total inertia of the shaft (both rotors and clutch)")
                      .range(1e-9, 1e6),
                  in("B", DataType::LREAL, 0.01, "N·m·s/rad", "viscous friction").range(0, 1e6),
                  in("T_C", DataType::LREAL, 0, "N·m", "Coulomb friction while moving").range(0, 1e6),
                  in("T_S", DataType::LREAL, 0, "N·m", "static (breakaway) friction at rest, >= T_C").range(0, 1e6)},
                 common_inputs(),
                 motion_outputs(kShaft),
                 {out("T_F", DataType::LREAL, "N·m", "friction torque acting on the shaft (viscous + Coulomb/static)"),
                  out("REST", DataType::BOOL, "", "shaft at rest (stuck)"), fault_output()}}),
    .dcc_standard = false,
    .plant = true,
    .states = model_states<drive::RigidShaft>({"omega", "phi", "alpha", "tf"}),
})};
}  // namespace rigid

namespace flywheel {
using B = Shaft<false>;

const BlockRegistration reg{with_state<B::State, B::reset, B::step>({
    .name = "LOAD_FLYWHEEL",
    .family = "plant",
    .summary = "Real linear load on the DUT shaft: flywheel inertia with viscous friction (docs/deml.md (3))",
    .algorithm = "J_EM·dω/dt + B_EM·ω = T_M − T_EXT, dφ/dt = ω; J_EM is all the inertia T_M drives (DUT rotor "
                 "included). RK4 at NSUB substeps of TA, torques held over TA. See docs/plant.md.",
    .pins = cat({{in("T_M", DataType::LREAL, 0, "N·m", "DUT torque (M_ACT of the drive)"),
                  in("T_EXT", DataType::LREAL, 0, "N·m", "external load torque acting against T_M"),
                  in("J_EM", DataType::LREAL, 0.0112, "kg·m²", "total inertia (flywheel + DUT rotor)").range(1e-9, 1e6),
                  in("B_EM", DataType::LREAL, 0.01, "N·m·s/rad", "viscous friction").range(0, 1e6)},
                 common_inputs(),
                 motion_outputs(kShaft),
                 {fault_output()}}),
    .dcc_standard = false,
    .plant = true,
    .states = model_states<drive::RigidShaft>({"omega", "phi", "alpha", "tf"}),
})};
}  // namespace flywheel

// --- LOAD_PENDULUM -------------------------------------------------------------

namespace pendulum {
enum : int { T_M, T_EXT, MASS, L, R, G, B_EM, J_ADD, C0 };
constexpr int M0 = C0 + kCommon, J_EM = M0 + kMotion, T_G = J_EM + 1, E = T_G + 1, FAULT = E + 1;

using State = Plant<drive::Pendulum>;

drive::PendulumParams params(const BlockIo& io) {
  return {io.lreal(MASS), io.lreal(L), io.lreal(R), io.lreal(G), io.lreal(B_EM), io.lreal(J_ADD)};
}

void write(BlockIo& io, const State& s, const drive::PendulumParams& p) {
  write_motion(io, M0, s.m.omega(), s.m.phi(), s.m.alpha());
  drive::put_lreal(io, J_EM, p.inertia());
  drive::put_lreal(io, T_G, s.m.gravity_torque(p));
  drive::put_lreal(io, E, s.m.energy(p));
  io.set_bool(FAULT, s.g.fault);
}

void reset(BlockIo& io, State& s) {
  s.m.reset(io.lreal(C0 + OMEGA0), io.lreal(C0 + PHI0));
  write(io, s, params(io));
}

void step(BlockIo& io, State& s) {
  if (io.boolean(C0 + S)) return reset(io, s);
  const auto p = params(io);
  s.g.w_max = io.lreal(C0 + W_MAX);
  s.m.advance(p, io.lreal(T_M) - io.lreal(T_EXT), io.ta_lreal(), nsub(io, C0, drive::Pendulum::lambda(p), s.sub), s.g);
  write(io, s, p);
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "LOAD_PENDULUM",
    .family = "plant",
    .summary = "Real nonlinear load on the DUT shaft: rigid pendulum (docs/deml.md (12)–(14))",
    .algorithm = "J·dω/dt = T_M − T_EXT − B_EM·ω − M·G·L·sin φ, dφ/dt = ω, J = J_ADD + (2/5)·M·R² + M·L² "
                 "(solid sphere of radius R at distance L, parallel-axis theorem); φ = 0 hangs down. RK4 at NSUB "
                 "substeps of TA, torques held over TA. See docs/plant.md.",
    .pins = cat({{in("T_M", DataType::LREAL, 0, "N·m", "DUT torque (M_ACT of the drive)"),
                  in("T_EXT", DataType::LREAL, 0, "N·m", "external load torque acting against T_M"),
                  in("M", DataType::LREAL, 0.5, "kg", "mass of the bob").range(0, 1e6),
                  in("L", DataType::LREAL, 0.21, "m", "pivot to centre of the bob").range(0, 1e3),
                  in("R", DataType::LREAL, 0.2424, "m", "radius of the bob (solid sphere)").range(0, 1e3),
                  in("G", DataType::LREAL, 9.81, "m/s²", "gravity").range(0, 1e3),
                  in("B_EM", DataType::LREAL, 0, "N·m·s/rad", "viscous friction").range(0, 1e6),
                  in("J_ADD", DataType::LREAL, 0, "kg·m²", "other inertia on the shaft (e.g. DUT rotor)").range(0, 1e6)},
                 common_inputs(),
                 motion_outputs(kShaft),
                 {out("J_EM", DataType::LREAL, "kg·m²", "total inertia J"),
                  out("T_G", DataType::LREAL, "N·m", "gravity torque M·G·L·sin φ"),
                  out("E", DataType::LREAL, "J", "mechanical energy ½·J·ω² + M·G·L·(1 − cos φ)"), fault_output()}}),
    .dcc_standard = false,
    .plant = true,
    .states = model_states<drive::Pendulum>({"omega", "phi", "alpha"}),
})};
}  // namespace pendulum

// --- MECH_2MASS ----------------------------------------------------------------

namespace twomass {
enum : int { T_M, T_L, J1, J2, B1, B2, K, D, C0 };
constexpr int M1 = C0 + kCommon, M2 = M1 + kMotion, T_SHAFT = M2 + kMotion, FAULT = T_SHAFT + 1;

using State = Plant<drive::TwoMass>;

drive::TwoMassParams params(const BlockIo& io) {
  return {io.lreal(J1), io.lreal(J2), io.lreal(B1), io.lreal(B2), io.lreal(K), io.lreal(D)};
}

void write(BlockIo& io, const State& s, const drive::TwoMassParams& p) {
  write_motion(io, M1, s.m.omega1(), s.m.phi1(), s.m.alpha1());
  write_motion(io, M2, s.m.omega2(), s.m.phi2(), s.m.alpha2());
  drive::put_lreal(io, T_SHAFT, s.m.shaft_torque(p));
  io.set_bool(FAULT, s.g.fault);
}

void reset(BlockIo& io, State& s) {
  s.m.reset(io.lreal(C0 + OMEGA0), io.lreal(C0 + PHI0), io.lreal(C0 + PHI0));
  write(io, s, params(io));
}

void step(BlockIo& io, State& s) {
  if (io.boolean(C0 + S)) return reset(io, s);
  const auto p = params(io);
  s.g.w_max = io.lreal(C0 + W_MAX);
  s.m.advance(p, io.lreal(T_M), io.lreal(T_L), io.ta_lreal(), nsub(io, C0, drive::TwoMass::lambda(p), s.sub), s.g);
  write(io, s, p);
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "MECH_2MASS",
    .family = "plant",
    .summary = "Two-mass test bench: DUT and dynamometer inertias on a flexible clutch",
    .algorithm = "J1·dω1/dt = T_M − B1·ω1 − T_SHAFT, J2·dω2/dt = T_SHAFT − T_L − B2·ω2, "
                 "T_SHAFT = K·(φ1 − φ2) + D·(ω1 − ω2). Undamped resonance √(K·(J1+J2)/(J1·J2)). RK4 at NSUB "
                 "substeps of TA, torques held over TA. No Coulomb friction in this model; S sets both sides to "
                 "OMEGA0 and PHI0 (clutch untwisted). See docs/plant.md.",
    .pins = cat({{in("T_M", DataType::LREAL, 0, "N·m", "torque on side 1 (DUT M_ACT)"),
                  in("T_L", DataType::LREAL, 0, "N·m", "load torque on side 2, acting against (dynamometer M_ACT)"),
                  in("J1", DataType::LREAL, 0.0056, "kg·m²", "inertia of side 1").range(1e-9, 1e6),
                  in("J2", DataType::LREAL, 0.0056, "kg·m²", "inertia of side 2").range(1e-9, 1e6),
                  in("B1", DataType::LREAL, 0.005, "N·m·s/rad", "viscous friction of side 1").range(0, 1e6),
                  in("B2", DataType::LREAL, 0.005, "N·m·s/rad", "viscous friction of side 2").range(0, 1e6),
                  in("K", DataType::LREAL, 1000, "N·m/rad", "clutch stiffness").range(0, 1e9),
                  in("D", DataType::LREAL, 0.05, "N·m·s/rad", "clutch damping").range(0, 1e6)},
                 common_inputs(),
                 motion_outputs(kSide1),
                 motion_outputs(kSide2),
                 {out("T_SHAFT", DataType::LREAL, "N·m", "clutch torque from side 1 to side 2"), fault_output()}}),
    .dcc_standard = false,
    .plant = true,
    .states = model_states<drive::TwoMass>({"omega1", "omega2", "phi1", "phi2", "alpha1", "alpha2"}),
})};
}  // namespace twomass

}  // namespace
}  // namespace fbc::blocks
