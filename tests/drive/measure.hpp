// Measurements on sampled signals for the drive tests.
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

namespace fbc::testing {

// The drive blocks' sampling time in these tests (the current controller's 125 µs), in s.
constexpr double kTa = 125e-6;
constexpr double kTwoPi = 2 * std::numbers::pi;

// Whole sampling periods in `seconds`.
inline int cycles(double seconds) { return static_cast<int>(std::lround(seconds / kTa)); }

// Instants at which x(t) crosses `level` upwards, linearly interpolated between samples t = k·dt.
inline std::vector<double> rising_crossings(const std::vector<double>& x, double dt, double level = 0) {
  std::vector<double> t;
  for (std::size_t k = 1; k < x.size(); ++k) {
    const double a = x[k - 1] - level, b = x[k] - level;
    if (a < 0 && b >= 0) t.push_back((static_cast<double>(k) - 1 + a / (a - b)) * dt);
  }
  return t;
}

// Mean period from the first to the last upward crossing; 0 when there are fewer than two.
inline double mean_period(const std::vector<double>& x, double dt, double level = 0) {
  const auto t = rising_crossings(x, dt, level);
  if (t.size() < 2) return 0;
  return (t.back() - t.front()) / static_cast<double>(t.size() - 1);
}

}  // namespace fbc::testing
