// A SINAMICS S120 drive axis as the mechanics sees it: setpoint channel with
// ramp-function generator, PI speed controller (or torque control), torque
// limits, the closed current/torque loop as a lag with one cycle of dead time,
// the speed measurement and the drive's own torque actual value (an estimate).
// The same model serves the PMSM servo (dynamometer) and the induction motor
// (DUT); only the defaults differ.
#pragma once

#include <cstddef>
#include <cstdint>

#include "blocks/drive/encoder.hpp"
#include "blocks/drive/numerics.hpp"

namespace fbc::drive {

struct AxisParams {
  int p1300 = 21;            // control mode: 20/21 speed control, 22/23 torque control
  bool on = true;            // 0: pulses inhibited, no torque
  double p0115_0 = 125e-6;   // s, current-controller sampling time
  double p0115_1 = 125e-6;   // s, speed-controller sampling time
  double t_iq = 250e-6;      // s, equivalent time constant of the closed current loop
  double m_max = 20;         // N·m, torque the motor and power unit can give
  double p1520 = 8, p1521 = -8;  // N·m, upper/lower torque limit
  double p1460 = 0.3;        // N·m·s/rad, speed controller Kp
  double p1462 = 0.021;      // s, speed controller Tn; 0: no integral action
  double p1082 = 1500;       // rpm, maximum speed, the reference of the ramp times
  double p1120 = 0, p1121 = 0;  // s, ramp-up / ramp-down time 0 ↔ p1082; 0: no ramp
  double p1441 = 0;          // s, smoothing of the speed actual value for the speed controller
  EncoderParams enc{0, 2, 0};  // p0408 = 0: the speed is read ideally from the mechanics
  double t_r0063 = 0.004;    // s, smoothing of r0063
  double t_r0080 = 0.002;    // s, smoothing of r0080
  double est_gain = 0;       // relative gain error of the torque estimate
  double est_offs = 0;       // N·m, offset of the torque estimate
};

struct AxisInputs {
  double n_set = 0;  // rpm, main speed setpoint (p1070)
  double m_set = 0;  // N·m, torque setpoint (p1503)
  double m_add = 0;  // N·m, supplementary torque (p1511)
  double omega = 0;  // rad/s, true shaft speed (mechanics)
  double phi = 0;    // rad, true shaft angle (mechanics)
};

class DriveAxis {
 public:
  void reset(const AxisParams& p, const AxisInputs& u);
  // Advances by ta: round(ta/p0115[0]) current-controller cycles, the speed
  // controller every round(p0115[1]/h) of them.
  void step(const AxisParams& p, const AxisInputs& u, double ta);

  double m_act() const { return m_mean_; }  // N·m, true torque, mean over the last step (for the mechanics)
  double m_now() const { return m_; }       // N·m, true torque at the end of the step
  double r0080() const { return est_; }     // N·m, the drive's torque actual value: estimate, smoothed
  double r0063() const { return n_smooth_ * 60.0 / 6.283185307179586; }  // rpm, speed actual smoothed
  double omega_meas() const { return w_ctrl_; }  // rad/s, speed actual the controller uses (after p1441)
  double r0061() const { return w_raw_ * 60.0 / 6.283185307179586; }  // rpm, speed actual unsmoothed
  double position() const { return pos_; }       // rad, measured position
  double r0079() const { return u_; }       // N·m, torque setpoint after the limits
  double r1480() const { return y_pi_; }    // N·m, speed controller PI output
  double r1150() const { return rfg_; }     // rpm, ramp-function generator output
  double r1538() const { return hi_; }      // N·m, effective upper torque limit
  double r1539() const { return lo_; }      // N·m, effective lower torque limit
  bool at_limit() const { return at_limit_; }
  bool fault() const { return fault_; }     // latched: a non-finite input was substituted

  // Its real-valued state (for linearisation): the encoder's (Encoder::reals_offset),
  // then kReals doubles from reals_offset() in the order the members are declared.
  static constexpr std::size_t kReals = 14;
  static constexpr std::size_t reals_offset() { return offsetof(DriveAxis, m_); }
  static constexpr std::size_t encoder_offset() { return offsetof(DriveAxis, enc_); }

 private:
  void speed_cycle(const AxisParams& p, const AxisInputs& u, double dt);
  void limits(const AxisParams& p);

  Encoder enc_;
  double m_ = 0, m_mean_ = 0, u_ = 0, u_prev_ = 0;
  double yi_ = 0, y_pi_ = 0, rfg_ = 0;
  double w_raw_ = 0, w_ctrl_ = 0, n_smooth_ = 0, pos_ = 0, est_ = 0;
  double hi_ = 0, lo_ = 0;
  LagFactor lag_ctrl_, lag_r0063_, lag_r0080_;  // derived from ta and the times: not state
  DecayFactor decay_iq_;
  // The step's split into current-controller cycles, derived from TA, p0115[0] and p0115[1]
  // and kept while they stay the same (not state): n cycles of h, the speed controller every k_n.
  struct CycleSplit {
    double ta = -1, p0115_0 = -1, p0115_1 = -1, h = 0;
    std::int32_t n = 1, k_n = 1;
  } split_;
  int phase_ = 0;  // current-controller cycles since the last speed-controller cycle
  bool at_limit_ = false, fault_ = false;
  // Fills what would be padding: reset() copies a whole DriveAxis, which would leave padding
  // bytes undefined, and a block state is compared byte for byte (interpreter against native).
  std::uint16_t unused_ = 0;
};

}  // namespace fbc::drive
