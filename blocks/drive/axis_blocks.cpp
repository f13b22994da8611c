// S120_SERVO (PMSM dynamometer) and S120_INDUCTION (the DUT): one drive-axis
// model (axis.hpp), one pin layout, different defaults. Pins named by their
// SINAMICS parameter are REAL, as a DCC chart reads and writes them; the
// simulation-only pins (the coupling to the mechanics, model settings) are LREAL.
#include "blocks/drive/axis.hpp"
#include "blocks/drive/block_util.hpp"
#include "blocks/drive/numerics.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {


enum : int {
  ON, P1300, P1070, P1503, P1511, P1520, P1521, P1460, P1462, P1082, P1120, P1121, P1441, P0408, P0418, P0115_0,
  P0115_1, M_MAX, T_IQ, T_R0063, T_R0080, EST_GAIN, EST_OFFS, OMEGA, PHI,
  M_ACT, R0080, R0063, R0061, R0079, R1480, R1150, R1538, R1539, POS, Q_LIM, FAULT
};

struct Defaults {
  double p1300, p1520, p1521, m_max, p1460, p1462, p1082, p1120, t_iq;
};

std::vector<PinSpec> axis_pins(const Defaults& d) {
  constexpr double kF = 3.4e38;
  return {
      in("ON", DataType::BOOL, 1, "", "1: pulses enabled; 0: pulse inhibit (no torque, controller and ramp reset)"),
      in("p1300", DataType::INT, d.p1300, "", "control mode: 20/21 speed control, 22/23 torque control"),
      in("p1070", DataType::REAL, 0, "rpm", "main speed setpoint, through the ramp-function generator"),
      in("p1503", DataType::REAL, 0, "N·m", "torque setpoint (torque control)"),
      in("p1511", DataType::REAL, 0, "N·m", "supplementary torque 1, added to the speed controller output or p1503"),
      in("p1520", DataType::REAL, d.p1520, "N·m", "upper torque limit"),
      in("p1521", DataType::REAL, d.p1521, "N·m", "lower torque limit (negative)"),
      in("p1460", DataType::REAL, d.p1460, "N·m·s/rad", "speed controller proportional gain Kp").range(0, kF),
      in("p1462", DataType::REAL, d.p1462, "s", "speed controller integral time Tn (SINAMICS shows ms); 0: P only")
          .range(0, kF),
      in("p1082", DataType::REAL, d.p1082, "rpm", "maximum speed: setpoint limit and reference of the ramp times")
          .range(0, kF),
      in("p1120", DataType::REAL, d.p1120, "s", "ramp-up time 0 → p1082; 0: no ramp").range(0, kF),
      in("p1121", DataType::REAL, d.p1120, "s", "ramp-down time p1082 → 0; 0: no ramp").range(0, kF),
      in("p1441", DataType::REAL, 0, "s", "smoothing of the speed actual value for the speed controller")
          .range(0, 10),
      in("p0408", DataType::DINT, 0, "", "encoder pulses per revolution; 0: speed read ideally from OMEGA")
          .range(0, 1 << 24),
      in("p0418", DataType::DINT, 2, "", "encoder fine resolution, bits per signal period").range(0, 24),
      in("p0115_0", DataType::REAL, 125e-6, "s", "current-controller sampling time p0115[0]").range(1e-6, 0.1),
      in("p0115_1", DataType::REAL, 125e-6, "s", "speed-controller sampling time p0115[1]").range(1e-6, 0.1),
      in("M_MAX", DataType::LREAL, d.m_max, "N·m", "torque the motor and power unit can give (clamps p1520/p1521)")
          .range(0, 1e6),
      in("T_IQ", DataType::LREAL, d.t_iq, "s", "equivalent time constant of the closed current loop").range(0, 1),
      in("T_R0063", DataType::LREAL, 0.004, "s", "smoothing time of r0063").range(0, 10),
      in("T_R0080", DataType::LREAL, 0.002, "s", "smoothing time of the torque actual value r0080").range(0, 10),
      in("EST_GAIN", DataType::LREAL, 0, "", "relative gain error of the torque estimate r0080 (0.05 = 5 % high)")
          .range(-1, 1),
      in("EST_OFFS", DataType::LREAL, 0, "N·m", "offset error of the torque estimate r0080"),
      in("OMEGA", DataType::LREAL, 0, "rad/s", "true shaft speed from the mechanics"),
      in("PHI", DataType::LREAL, 0, "rad", "true shaft angle from the mechanics"),
      out("M_ACT", DataType::LREAL, "N·m", "true motor torque, mean over TA: wire to the mechanics"),
      out("r0080", DataType::REAL, "N·m", "torque actual value: the drive's estimate, smoothed"),
      out("r0063", DataType::REAL, "rpm", "speed actual value, smoothed"),
      out("r0061", DataType::REAL, "rpm", "speed actual value, unsmoothed"),
      out("r0079", DataType::REAL, "N·m", "torque setpoint total, after the limits"),
      out("r1480", DataType::REAL, "N·m", "speed controller PI output"),
      out("r1150", DataType::REAL, "rpm", "ramp-function generator output"),
      out("r1538", DataType::REAL, "N·m", "effective upper torque limit"),
      out("r1539", DataType::REAL, "N·m", "effective lower torque limit"),
      out("POS", DataType::LREAL, "rad", "measured position (quantised when p0408 > 0)"),
      out("Q_LIM", DataType::BOOL, "", "torque setpoint at a limit"),
      out("FAULT", DataType::BOOL, "", "latched: a non-finite input was substituted"),
  };
}

drive::AxisParams params(const BlockIo& io) {
  drive::AxisParams p;
  p.p1300 = io.int16(P1300);
  p.on = io.boolean(ON);
  p.p0115_0 = io.real(P0115_0);
  p.p0115_1 = io.real(P0115_1);
  p.t_iq = io.lreal(T_IQ);
  p.m_max = io.lreal(M_MAX);
  p.p1520 = io.real(P1520);
  p.p1521 = io.real(P1521);
  p.p1460 = io.real(P1460);
  p.p1462 = io.real(P1462);
  p.p1082 = io.real(P1082);
  p.p1120 = io.real(P1120);
  p.p1121 = io.real(P1121);
  p.p1441 = io.real(P1441);
  p.enc = {io.dint(P0408), io.dint(P0418), 0};
  p.t_r0063 = io.lreal(T_R0063);
  p.t_r0080 = io.lreal(T_R0080);
  p.est_gain = io.lreal(EST_GAIN);
  p.est_offs = io.lreal(EST_OFFS);
  return p;
}

drive::AxisInputs inputs(const BlockIo& io) {
  return {io.real(P1070), io.real(P1503), io.real(P1511), io.lreal(OMEGA), io.lreal(PHI)};
}

struct State {
  drive::DriveAxis a;
};

void write(BlockIo& io, const drive::DriveAxis& a) {
  drive::put_lreal(io, M_ACT, a.m_act());
  drive::put_real(io, R0080, a.r0080());
  drive::put_real(io, R0063, a.r0063());
  drive::put_real(io, R0061, a.r0061());
  drive::put_real(io, R0079, a.r0079());
  drive::put_real(io, R1480, a.r1480());
  drive::put_real(io, R1150, a.r1150());
  drive::put_real(io, R1538, a.r1538());
  drive::put_real(io, R1539, a.r1539());
  drive::put_lreal(io, POS, a.position());
  io.set_bool(Q_LIM, a.at_limit());
  io.set_bool(FAULT, a.fault());
}

void reset(BlockIo& io, State& s) {
  s.a.reset(params(io), inputs(io));
  write(io, s.a);
}

void step(BlockIo& io, State& s) {
  s.a.step(params(io), inputs(io), io.ta_lreal());
  write(io, s.a);
}

constexpr std::string_view kAlgorithm =
    "Per current-controller cycle h = TA/round(TA/p0115_0): m(k) = a·m(k−1) + (1−a)·u(k−1), a = e^(−h/T_IQ) (closed "
    "current loop as a first-order lag behind one cycle of dead time); M_ACT = mean of m over TA. Every "
    "round(p0115_1/h) cycles the setpoint u is computed: speed control (p1300 = 20/21): ramp-function generator "
    "toward p1070 (limited to ±p1082) at p1082/p1120 rpm/s while |n| rises, p1082/p1121 while it falls; "
    "e = n_rfg − ω_meas; YI += (Ts/p1462)·p1460·e; u = p1460·e + YI + p1511; torque control (p1300 = 22/23): "
    "u = p1503 + p1511. u is limited to [p1521, p1520] ∩ [−M_MAX, M_MAX]; the integrator holds while it would "
    "drive u further into a limit and stays within the limits. ω_meas: OMEGA (p0408 = 0) or the encoder model on "
    "PHI, smoothed by p1441. r0080 = PT1((1 + EST_GAIN)·m + EST_OFFS, T_R0080); r0063 = PT1(ω_meas, T_R0063). "
    "ON = 0 or another p1300: no torque, integrator and ramp at 0. See docs/plant.md.";

std::vector<StateVar> axis_states() {
  using drive::DriveAxis, drive::Encoder;
  std::vector<StateVar> v;
  drive::add_lreal_states(v, offsetof(State, a) + DriveAxis::encoder_offset() + Encoder::reals_offset(),
                          Encoder::kReals, {"enc_pos", "enc_w_raw", "enc_w"});
  drive::add_lreal_states(v, offsetof(State, a) + DriveAxis::reals_offset(), DriveAxis::kReals,
                          {"m", "m_mean", "u", "u_prev", "yi", "y_pi", "rfg", "w_raw", "w_ctrl", "n_smooth", "pos",
                           "est", "hi", "lo"});
  return v;
}

BlockType axis_type(std::string_view name, std::string_view summary, const Defaults& d) {
  return with_state<State, reset, step>({
      .name = name,
      .family = "drive",
      .summary = summary,
      .algorithm = kAlgorithm,
      .pins = axis_pins(d),
      .dcc_standard = false,
      .plant = true,
      .states = axis_states(),
  });
}

// Defaults: p1300, p1520, p1521, M_MAX, p1460, p1462, p1082, p1120 = p1121, T_IQ (docs/plant.md).
const BlockRegistration servo{
    axis_type("S120_SERVO", "SINAMICS S120 servo axis (PMSM dynamometer): torque or speed control, torque limits",
              {23, 7.3, -7.3, 22, 0.3, 0.021, 3000, 0, 250e-6})};
const BlockRegistration induction{
    axis_type("S120_INDUCTION", "SINAMICS S120 vector axis (induction DUT): speed control with ramp, torque estimate",
              {21, 8, -8, 40, 0.3, 0.021, 1500, 1.25, 500e-6})};

}  // namespace
}  // namespace fbc::blocks
