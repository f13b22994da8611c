#include "blocks/drive/mechanics.hpp"

#include <algorithm>
#include <cmath>

#include "blocks/drive/numerics.hpp"

namespace fbc::drive {
namespace {

using Vec2 = Eigen::Vector2d;
using Vec4 = Eigen::Vector4d;

constexpr double kMinInertia = 1e-9;  // kg·m²: a zero inertia would divide by zero

double pos(double v) { return std::isfinite(v) ? std::max(v, 0.0) : 0.0; }
double inertia(double j) { return std::isfinite(j) ? std::max(j, kMinInertia) : kMinInertia; }

// The same, where the model integrates: a parameter outside the model's domain (a negative or
// non-finite damping, stiffness or friction; an inertia under 1e-9 kg·m²) is replaced so the state
// stays finite, and the model flags that it no longer computes what it was given.
double pos(double v, Guard& g) {
  if (std::isfinite(v) && v >= 0) [[likely]] return v;
  g.fault = true;
  return pos(v);
}
double inertia(double j, Guard& g) {
  if (std::isfinite(j) && j >= kMinInertia) [[likely]] return j;
  g.fault = true;
  return inertia(j);
}

int checked_substeps(int nsub, Guard& g) {
  if (nsub > 0) return nsub;
  g.fault = true;  // too stiff for kMaxSubsteps: integrate anyway, the speed guard catches divergence
  return kMaxSubsteps;
}

// Speed bound and finiteness of a state after an advance. Returns false when
// the state is lost (non-finite); the caller then restarts it at rest.
bool guard_speed(double& w, Guard& g) {
  if (!std::isfinite(w)) {
    g.fault = true;
    return false;
  }
  // bounded so that ω², energies and rpm stay far inside double range
  const bool sane_limit = std::isfinite(g.w_max) && g.w_max > 0;
  if (!sane_limit) g.fault = true;  // no bound given: 1e4 rad/s, and said
  const double lim = sane_limit ? std::min(g.w_max, 1e7) : 1e4;
  if (std::abs(w) > lim) {
    w = std::copysign(lim, w);
    g.fault = true;
  }
  return true;
}

}  // namespace

// --- rigid shaft -------------------------------------------------------------

void RigidShaft::reset(double omega0, double phi0) {
  w_ = std::isfinite(omega0) ? omega0 : 0.0;
  phi_ = std::isfinite(phi0) ? phi0 : 0.0;
  alpha_ = 0;
  tf_ = 0;
}

double RigidShaft::lambda(const RigidParams& p) { return pos(p.b) / inertia(p.j); }

void RigidShaft::advance(const RigidParams& p, double t_net, double ta, int nsub, Guard& g) {
  RigidParams q{inertia(p.j, g), pos(p.b, g), pos(p.tc, g), 0};
  q.ts = std::max(pos(p.ts, g), q.tc);
  const double t = sane(t_net, g.fault);
  const int n = checked_substeps(nsub, g);
  const double h = ta / n;
  const double w0 = w_;
  for (int k = 0; k < n; ++k) substep(q, t, h);
  if (!guard_speed(w_, g) || !std::isfinite(phi_)) reset(0, 0);
  alpha_ = ta > 0 ? (w_ - w0) / ta : 0;
}

// Within one motion phase (sign of the Coulomb term fixed) the shaft is linear
// with constant input, so the instant ω reaches zero is known in closed form:
// there the shaft stops, and the stick test decides how the substep goes on.
void RigidShaft::substep(const RigidParams& p, double t, double h) {
  double left = h;
  for (int pass = 0; pass < 3 && left > 0; ++pass) {
    double dir;
    if (w_ == 0.0) {
      if (std::abs(t) <= p.ts) {  // sticks: static friction balances the torque
        tf_ = -t;
        return;
      }
      dir = t > 0 ? 1.0 : -1.0;  // breaks away in the direction of the torque
    } else {
      dir = w_ > 0 ? 1.0 : -1.0;
    }
    const double drive = t - p.tc * dir;  // torque minus Coulomb friction, constant in this phase
    auto f = [&](const Vec2& x) { return Vec2((drive - p.b * x[0]) / p.j, x[0]); };
    const Vec2 x(w_, phi_);
    Vec2 xn = rk4<2>(x, left, f);
    if (xn[0] * dir >= 0) {  // no reversal within the step
      w_ = xn[0];
      phi_ = xn[1];
      tf_ = -p.b * w_ - (w_ != 0.0 ? p.tc * dir : 0.0);
      return;
    }
    // ω crosses zero: time to the crossing from ω(τ) = ω∞ + (ω0 − ω∞)·e^(−kτ).
    const double k = p.b / p.j, a = drive / p.j;
    double tau;
    if (k * left < 1e-12) {
      tau = -w_ / a;
    } else {
      const double w_inf = a / k;
      const double r = (w_ - w_inf) / -w_inf;
      tau = r > 1 ? std::log(r) / k : left;
    }
    tau = std::isfinite(tau) ? std::clamp(tau, 0.0, left) : left;
    xn = rk4<2>(x, tau, f);
    w_ = 0.0;
    phi_ = xn[1];
    left -= tau;
  }
  if (w_ == 0.0) tf_ = std::clamp(-t, -p.ts, p.ts);
}

// --- two-mass system -----------------------------------------------------------

void TwoMass::reset(double omega0, double phi1, double phi2) {
  const double w = std::isfinite(omega0) ? omega0 : 0.0;
  x_[0] = w;
  x_[1] = w;
  x_[2] = std::isfinite(phi1) ? phi1 : 0.0;
  x_[3] = std::isfinite(phi2) ? phi2 : 0.0;
  a_[0] = a_[1] = 0;
}

double TwoMass::lambda(const TwoMassParams& p) {
  const double inv = 1.0 / inertia(p.j1) + 1.0 / inertia(p.j2);
  return std::sqrt(pos(p.k) * inv) + pos(p.d) * inv + pos(p.b1) / inertia(p.j1) + pos(p.b2) / inertia(p.j2);
}

double TwoMass::shaft_torque(const TwoMassParams& p) const {
  return pos(p.k) * (x_[2] - x_[3]) + pos(p.d) * (x_[0] - x_[1]);
}

void TwoMass::advance(const TwoMassParams& p, double t_m, double t_l, double ta, int nsub, Guard& g) {
  const double j1 = inertia(p.j1, g), j2 = inertia(p.j2, g), b1 = pos(p.b1, g), b2 = pos(p.b2, g), k = pos(p.k, g),
               d = pos(p.d, g);
  const double tm = sane(t_m, g.fault), tl = sane(t_l, g.fault);
  const int n = checked_substeps(nsub, g);
  const double h = ta / n;
  auto f = [&](const Vec4& x) {
    const double ts = k * (x[2] - x[3]) + d * (x[0] - x[1]);
    return Vec4((tm - b1 * x[0] - ts) / j1, (-tl - b2 * x[1] + ts) / j2, x[0], x[1]);
  };
  Eigen::Map<Vec4> x(x_);
  const double w1 = x_[0], w2 = x_[1];
  for (int s = 0; s < n; ++s) x = rk4<4>(Vec4(x), h, f);
  const bool ok = guard_speed(x_[0], g) && guard_speed(x_[1], g) && std::isfinite(x_[2]) && std::isfinite(x_[3]);
  if (!ok) reset(0, 0, 0);
  a_[0] = ta > 0 ? (x_[0] - w1) / ta : 0;
  a_[1] = ta > 0 ? (x_[1] - w2) / ta : 0;
}

// --- pendulum ------------------------------------------------------------------

void Pendulum::reset(double omega0, double phi0) {
  x_[0] = std::isfinite(omega0) ? omega0 : 0.0;
  x_[1] = std::isfinite(phi0) ? phi0 : 0.0;
  alpha_ = 0;
}

double Pendulum::lambda(const PendulumParams& p) {
  const double j = inertia(p.inertia());
  return std::sqrt(pos(p.m) * std::abs(p.g) * pos(p.l) / j) + pos(p.b) / j;
}

double Pendulum::gravity_torque(const PendulumParams& p) const { return p.m * p.g * p.l * std::sin(x_[1]); }

double Pendulum::energy(const PendulumParams& p) const {
  return 0.5 * p.inertia() * x_[0] * x_[0] + p.m * p.g * p.l * (1.0 - std::cos(x_[1]));
}

void Pendulum::advance(const PendulumParams& p, double t_net, double ta, int nsub, Guard& g) {
  const double j = inertia(p.inertia(), g), b = pos(p.b, g), mgl = pos(p.m, g) * sane(p.g, g.fault) * pos(p.l, g);
  const double t = sane(t_net, g.fault);
  const int n = checked_substeps(nsub, g);
  const double h = ta / n;
  auto f = [&](const Vec2& x) { return Vec2((t - b * x[0] - mgl * std::sin(x[1])) / j, x[0]); };
  Eigen::Map<Vec2> x(x_);
  const double w0 = x_[0];
  for (int s = 0; s < n; ++s) x = rk4<2>(Vec2(x), h, f);
  if (!guard_speed(x_[0], g) || !std::isfinite(x_[1])) reset(0, 0);
  alpha_ = ta > 0 ? (x_[0] - w0) / ta : 0;
}

}  // namespace fbc::drive
