#include "blocks/drive/encoder.hpp"

#include <algorithm>
#include <cmath>

#include "blocks/drive/numerics.hpp"

namespace fbc::drive {
namespace {
constexpr double kMaxCount = 9.0e15;  // below 2^53: counts stay exact in double
}

double EncoderParams::counts_per_rev() const {
  if (pulses <= 0) return 0;
  return static_cast<double>(pulses) * std::ldexp(1.0, std::clamp(fine_bits, 0, 24));
}

void Encoder::reset(const EncoderParams& p, double phi) {
  cpr_ = p.counts_per_rev();
  const double x = std::isfinite(phi) ? phi : 0.0;
  const double c = cpr_ > 0 ? std::floor(x * cpr_ / kTwoPi) : 0.0;
  count_ = std::abs(c) < kMaxCount ? static_cast<std::int64_t>(c) : 0;
  pos_ = cpr_ > 0 ? static_cast<double>(count_) * kTwoPi / cpr_ : x;
  w_raw_ = w_ = 0;
}

bool Encoder::sample(const EncoderParams& p, double phi, double dt) {
  const double cpr = p.counts_per_rev();
  if (!std::isfinite(phi) || std::abs(phi) * std::max(cpr, 1.0) / kTwoPi >= kMaxCount || !(dt > 0)) return false;
  if (cpr != cpr_) {  // resolution changed: restart counting, keep the speed
    const double w = w_;
    reset(p, phi);
    w_raw_ = w_ = w;
    return true;
  }
  double pos;
  if (cpr > 0) {
    const auto c = static_cast<std::int64_t>(std::floor(phi * cpr / kTwoPi));
    pos = static_cast<double>(c) * kTwoPi / cpr;
    w_raw_ = static_cast<double>(c - count_) * kTwoPi / (cpr * dt);
    count_ = c;
  } else {
    pos = phi;
    w_raw_ = (phi - pos_) / dt;
  }
  pos_ = pos;
  w_ = lag_.smooth(w_, w_raw_, dt, p.t_smooth);
  return true;
}

}  // namespace fbc::drive
