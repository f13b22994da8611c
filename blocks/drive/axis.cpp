#include "blocks/drive/axis.hpp"

#include <algorithm>
#include <cmath>

#include "blocks/drive/numerics.hpp"

namespace fbc::drive {
namespace {

constexpr double kRpmToRadS = kTwoPi / 60.0;
constexpr int kMaxCurrentCycles = 1000;  // per block step

bool speed_mode(int p1300) { return p1300 == 20 || p1300 == 21; }
bool torque_mode(int p1300) { return p1300 == 22 || p1300 == 23; }

// round(span / period) in [1, most]; a non-finite or non-positive ratio counts as 1.
int cycles(double span, double period, int most) {
  const double r = span / period;
  if (!(r >= 1)) return 1;
  return r >= most ? most : static_cast<int>(std::lround(r));
}

double nonneg(double v) { return std::isfinite(v) && v > 0 ? v : 0.0; }

// One ramp-function generator step toward target: ramp-up rate while |y|
// grows (moving away from zero), ramp-down rate while it shrinks.
double ramp(double y, double target, double dt, const AxisParams& p) {
  const double d = target - y;
  if (d == 0) return y;
  const bool up = y == 0 || (y > 0) == (d > 0);
  const double t = up ? p.p1120 : p.p1121;
  if (!(t > 0)) return target;
  const double step = nonneg(p.p1082) / t * dt;
  if (std::abs(d) <= step) return target;
  return y + std::copysign(step, d);
}

}  // namespace

void DriveAxis::reset(const AxisParams& p, const AxisInputs& u) {
  *this = DriveAxis{};
  enc_.reset(p.enc, u.phi);
  pos_ = p.enc.counts_per_rev() > 0 ? enc_.position() : (std::isfinite(u.phi) ? u.phi : 0.0);
  limits(p);
}

void DriveAxis::limits(const AxisParams& p) {
  const double mmax = nonneg(p.m_max);
  hi_ = std::clamp(std::isfinite(p.p1520) ? p.p1520 : 0.0, -mmax, mmax);
  lo_ = std::clamp(std::isfinite(p.p1521) ? p.p1521 : 0.0, -mmax, mmax);
  if (lo_ > hi_) lo_ = hi_;  // crossed limits: the upper one wins, as INT does with LL >= LU
}

void DriveAxis::step(const AxisParams& p, const AxisInputs& in, double ta) {
  AxisInputs u;
  u.n_set = sane(in.n_set, fault_);
  u.m_set = sane(in.m_set, fault_);
  u.m_add = sane(in.m_add, fault_);
  u.omega = sane(in.omega, fault_);
  u.phi = sane(in.phi, fault_, u.phi);
  limits(p);

  // speed measurement, once per step (the mechanics' value is held over ta)
  double w_meas = u.omega;
  if (p.enc.counts_per_rev() > 0) {
    if (!enc_.sample(p.enc, u.phi, ta)) fault_ = true;
    w_meas = enc_.speed_raw();
    pos_ = enc_.position();
  } else {
    pos_ = u.phi;
  }
  w_raw_ = w_meas;
  w_ctrl_ = lag_ctrl_.smooth(w_ctrl_, w_meas, ta, p.p1441);
  n_smooth_ = lag_r0063_.smooth(n_smooth_, w_meas, ta, p.t_r0063);

  const bool active = p.on && (speed_mode(p.p1300) || torque_mode(p.p1300));
  // == is false for a NaN: never taken as known, worked out anew
  if (!(ta == split_.ta && p.p0115_0 == split_.p0115_0 && p.p0115_1 == split_.p0115_1)) {
    const int cur = cycles(ta, p.p0115_0, kMaxCurrentCycles);
    const double step = ta / cur;
    split_ = {ta, p.p0115_0, p.p0115_1, step, cur, cycles(p.p0115_1, step, kMaxCurrentCycles)};
  }
  const int n = split_.n;
  const double h = split_.h;
  const int k_n = split_.k_n;
  const double a = decay_iq_.get(h, p.t_iq);

  if (!active) {  // pulses inhibited: no current, controller and ramp start from zero
    m_ = m_mean_ = u_ = u_prev_ = yi_ = y_pi_ = rfg_ = 0;
    at_limit_ = false;
    phase_ = 0;
  } else {
    double sum = 0;
    for (int c = 0; c < n; ++c) {
      // closed current loop: first-order lag fed by the setpoint of the previous cycle
      m_ = a * m_ + (1 - a) * u_prev_;
      sum += m_;
      if (phase_ == 0) speed_cycle(p, u, k_n * h);
      // (phase_ + 1) % k_n, without a division while phase_ stays below k_n (it leaves that only
      // when p0115[1] shrinks between steps)
      phase_ = phase_ + 1 < k_n ? phase_ + 1 : (phase_ + 1) % k_n;
      u_prev_ = u_;
    }
    m_mean_ = sum / n;
  }

  const double est = active ? (1 + p.est_gain) * m_ + p.est_offs : 0.0;
  est_ = lag_r0080_.smooth(est_, std::isfinite(est) ? est : 0.0, ta, p.t_r0080);
}

void DriveAxis::speed_cycle(const AxisParams& p, const AxisInputs& u, double dt) {
  double total;
  if (speed_mode(p.p1300)) {
    const double nmax = nonneg(p.p1082);
    rfg_ = ramp(rfg_, std::clamp(u.n_set, -nmax, nmax), dt, p);
    const double e = rfg_ * kRpmToRadS - w_ctrl_;
    const double kp = std::isfinite(p.p1460) ? p.p1460 : 0.0;
    const double tn = nonneg(p.p1462);
    const double di = tn > 0 ? dt / std::max(tn, dt) * kp * e : 0.0;
    double yi = tn > 0 ? std::clamp(yi_ + di, lo_, hi_) : 0.0;
    total = kp * e + yi + u.m_add;
    // anti-windup: the integrator holds while it would drive the torque further into a limit
    if ((total > hi_ && di > 0) || (total < lo_ && di < 0)) {
      yi = tn > 0 ? std::clamp(yi_, lo_, hi_) : 0.0;
      total = kp * e + yi + u.m_add;
    }
    yi_ = yi;
    y_pi_ = kp * e + yi;
  } else {
    rfg_ = w_ctrl_ / kRpmToRadS;  // tracks the speed: a switch to speed control starts from it
    yi_ = y_pi_ = 0;
    total = u.m_set + u.m_add;
  }
  at_limit_ = total >= hi_ || total <= lo_;
  u_ = std::clamp(total, lo_, hi_);
}

}  // namespace fbc::drive
