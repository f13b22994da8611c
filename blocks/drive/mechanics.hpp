// Test-bench mechanics and real loads, as plain models: a rigid shaft with
// viscous, Coulomb and static friction; two inertias on a flexible clutch; a
// rigid pendulum. Each advances by one chart cycle TA with its torques held
// (zero-order hold) and integrates with RK4 at substeps of TA. State is plain
// doubles so a model can live in a block's trivially copyable state.
#pragma once

#include <cstddef>

namespace fbc::drive {

// Common to all models: speed bound and the latched fault flag.
struct Guard {
  double w_max = 1e4;  // rad/s; beyond it the speed is clamped and the model flags itself
  bool fault = false;  // latched: a non-finite input, a clamped speed or a model too stiff to integrate
};

// J·dω/dt = T − B·ω − Tf(ω, T), dφ/dt = ω, T = T_M − T_L (drive minus load).
// Tf: Coulomb friction Tc·sign(ω) while moving; at rest the shaft sticks while
// |T| <= Ts (static friction, Ts >= Tc) and breaks away when |T| > Ts.
struct RigidParams {
  double j = 0.0112;  // kg·m²
  double b = 0.01;    // N·m·s/rad
  double tc = 0;      // N·m, Coulomb friction
  double ts = 0;      // N·m, static (breakaway) friction; below Tc it is taken as Tc
};

class RigidShaft {
 public:
  void reset(double omega0, double phi0);
  // Advances by ta in n substeps (n from substeps()); t_net = T_M − T_L in N·m.
  void advance(const RigidParams& p, double t_net, double ta, int nsub, Guard& g);

  double omega() const { return w_; }     // rad/s
  double phi() const { return phi_; }     // rad, not wrapped
  double alpha() const { return alpha_; } // rad/s², mean over the last advance
  double friction() const { return tf_; } // N·m, friction torque acting at the end of the advance (B·ω included)
  bool at_rest() const { return w_ == 0.0; }
  static double lambda(const RigidParams& p);  // fastest eigenvalue magnitude, 1/s
  // Its state for linearisation: kReals doubles from reals_offset(): ω, φ, α, friction torque.
  static constexpr std::size_t kReals = 4;
  static constexpr std::size_t reals_offset() { return offsetof(RigidShaft, w_); }

 private:
  void substep(const RigidParams& p, double t, double h);
  double w_ = 0, phi_ = 0, alpha_ = 0, tf_ = 0;
};

// Two inertias on a flexible clutch (stiffness K, damping D):
//   J1·dω1/dt = T_M − B1·ω1 − K·(φ1 − φ2) − D·(ω1 − ω2)
//   J2·dω2/dt = −T_L − B2·ω2 + K·(φ1 − φ2) + D·(ω1 − ω2)
struct TwoMassParams {
  double j1 = 0.0056, j2 = 0.0056;  // kg·m²
  double b1 = 0.005, b2 = 0.005;    // N·m·s/rad
  double k = 1000;                  // N·m/rad
  double d = 0.05;                  // N·m·s/rad
};

class TwoMass {
 public:
  void reset(double omega0, double phi1, double phi2);
  void advance(const TwoMassParams& p, double t_m, double t_l, double ta, int nsub, Guard& g);

  double omega1() const { return x_[0]; }
  double omega2() const { return x_[1]; }
  double phi1() const { return x_[2]; }
  double phi2() const { return x_[3]; }
  double alpha1() const { return a_[0]; }  // rad/s², means over the last advance
  double alpha2() const { return a_[1]; }
  double shaft_torque(const TwoMassParams& p) const;  // N·m, K·Δφ + D·Δω, transmitted from side 1 to side 2
  static double lambda(const TwoMassParams& p);
  // Its state for linearisation: kReals doubles from reals_offset(): ω1, ω2, φ1, φ2, α1, α2.
  static constexpr std::size_t kReals = 6;
  static constexpr std::size_t reals_offset() { return offsetof(TwoMass, x_); }

 private:
  double x_[4] = {0, 0, 0, 0};  // ω1, ω2, φ1, φ2
  double a_[2] = {0, 0};
};

// Rigid pendulum on the DUT shaft (deml.md (12)–(14)):
//   J·dω/dt = T_M − T_ext − B·ω − m·g·l·sin φ,  J = J_add + (2/5)·m·R² + m·l²
// φ = 0 hangs down.
struct PendulumParams {
  double m = 0.5;      // kg
  double l = 0.21;     // m, pivot to centre of the bob
  double r = 0.2424;   // m, radius of the (solid sphere) bob
  double g = 9.81;     // m/s²
  double b = 0;        // N·m·s/rad
  double j_add = 0;    // kg·m², other inertia on the shaft (e.g. the DUT rotor)
  double inertia() const { return j_add + 0.4 * m * r * r + m * l * l; }
};

class Pendulum {
 public:
  void reset(double omega0, double phi0);
  void advance(const PendulumParams& p, double t_net, double ta, int nsub, Guard& g);

  double omega() const { return x_[0]; }
  double phi() const { return x_[1]; }
  double alpha() const { return alpha_; }
  double gravity_torque(const PendulumParams& p) const;  // N·m, m·g·l·sin φ
  double energy(const PendulumParams& p) const;          // J, ½·J·ω² + m·g·l·(1 − cos φ)
  static double lambda(const PendulumParams& p);
  // Its state for linearisation: kReals doubles from reals_offset(): ω, φ, α.
  static constexpr std::size_t kReals = 3;
  static constexpr std::size_t reals_offset() { return offsetof(Pendulum, x_); }

 private:
  double x_[2] = {0, 0};  // ω, φ
  double alpha_ = 0;
};

}  // namespace fbc::drive
