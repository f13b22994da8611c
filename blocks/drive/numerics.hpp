// Numerics shared by the plant models: the fixed-step RK4, the substep count,
// exact first-order smoothing and the "never NaN/INF" guard for doubles.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

namespace fbc::drive {

// One classical Runge-Kutta step of dx/dt = f(x), the inputs held constant
// over h (zero-order hold from the chart's cycle).
template <int N, class F>
Eigen::Matrix<double, N, 1> rk4(const Eigen::Matrix<double, N, 1>& x, double h, F&& f) {
  const Eigen::Matrix<double, N, 1> k1 = f(x);
  const Eigen::Matrix<double, N, 1> k2 = f(x + 0.5 * h * k1);
  const Eigen::Matrix<double, N, 1> k3 = f(x + 0.5 * h * k2);
  const Eigen::Matrix<double, N, 1> k4 = f(x + h * k3);
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

inline constexpr double kMaxSubstep = 25e-6;  // s: finer than the 125 µs current controller
inline constexpr int kMaxSubsteps = 10000;    // per TA; beyond this the model flags itself stiff

// Substeps per TA: at least `requested` (0 = automatic), at least enough for
// h <= 25 µs, and enough that h·|λ|max <= 0.5 (RK4 is stable to 2.78 and
// accurate well below 1). Returns 0 when even kMaxSubsteps is not enough.
inline int substeps(int requested, double ta, double lambda_max) {
  double n = std::max({1.0, static_cast<double>(requested), std::ceil(ta / kMaxSubstep - 1e-9)});
  if (std::isfinite(lambda_max) && lambda_max > 0) n = std::max(n, std::ceil(ta * lambda_max / 0.5));
  if (!(n <= kMaxSubsteps)) return 0;
  return static_cast<int>(n);
}

// Exact discretisation of a first-order lag T·dy/dt + y = x with x held over
// dt: y += (1 - e^(-dt/T))·(x - y). T <= 0 passes x through.
inline double smooth(double y, double x, double dt, double t) {
  if (!(t > 0)) return x;
  return y + (1.0 - std::exp(-dt / t)) * (x - y);
}

// The factor 1 − e^(−dt/T) of smooth(), kept while dt and T stay the same: the
// drive models smooth several values every 125 µs with unchanging times, and
// exp() was a fifth of a bench simulation. Same arithmetic, same bits.
class LagFactor {
 public:
  double smooth(double y, double x, double dt, double t) {
    if (!(t > 0)) return x;
    if (dt != dt_ || t != t_) {
      dt_ = dt;
      t_ = t;
      f_ = 1.0 - std::exp(-dt / t);
    }
    return y + f_ * (x - y);
  }

 private:
  double dt_ = -1, t_ = -1, f_ = 0;
};

// e^(−h/T) (0 for T <= 0), kept while h and T stay the same.
class DecayFactor {
 public:
  double get(double h, double t) {
    if (h != h_ || t != t_) {
      h_ = h;
      t_ = t;
      a_ = t > 0 ? std::exp(-h / t) : 0.0;
    }
    return a_;
  }

 private:
  double h_ = -1, t_ = -1, a_ = 0;
};

inline bool finite(double v) { return std::isfinite(v); }

// A double input from outside: NaN/INF read as `substitute`, and flagged.
inline double sane(double v, bool& bad, double substitute = 0.0) {
  if (std::isfinite(v)) return v;
  bad = true;
  return substitute;
}

// A value written to a REAL pin: finite and within float range.
inline float to_real(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  if (std::isnan(v)) return 0.0f;
  return static_cast<float>(std::clamp(v, -kMax, kMax));
}

// A value written to an LREAL pin: NaN becomes 0, ±INF the largest double.
inline double to_lreal(double v) {
  constexpr double kMax = std::numeric_limits<double>::max();
  if (std::isnan(v)) return 0.0;
  return std::clamp(v, -kMax, kMax);
}

inline constexpr double kTwoPi = 6.283185307179586476925;
inline constexpr double kRadPerSToRpm = 60.0 / kTwoPi;

}  // namespace fbc::drive
