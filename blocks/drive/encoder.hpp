// Incremental encoder as a drive evaluates it: the shaft angle quantised to
// counts, the speed from the count difference over one sampling period,
// smoothed by a first-order lag.
#pragma once

#include <cstddef>
#include <cstdint>

#include "blocks/drive/numerics.hpp"

namespace fbc::drive {

struct EncoderParams {
  int pulses = 2048;   // p0408, signal periods per revolution; 0 = ideal (no quantisation)
  int fine_bits = 2;   // p0418, counts per signal period = 2^fine_bits (2: the 4 edges of a square wave)
  double t_smooth = 0; // s, smoothing of the speed (p1441)
  double counts_per_rev() const;  // 0 when ideal
};

class Encoder {
 public:
  // Starts counting at angle phi, speed 0.
  void reset(const EncoderParams& p, double phi);
  // One sample at the true angle phi (rad), dt after the previous one. Returns
  // false for a non-finite angle or one too large to count (the sample is skipped).
  bool sample(const EncoderParams& p, double phi, double dt);

  double position() const { return pos_; }   // rad, quantised
  double speed_raw() const { return w_raw_; } // rad/s, count difference over dt
  double speed() const { return w_; }         // rad/s, smoothed
  std::int64_t count() const { return count_; }

  // Its real-valued state, doubles in this order: position, raw speed, speed
  // (for linearisation; the count is logic state).
  static constexpr std::size_t kReals = 3;
  static constexpr std::size_t reals_offset() { return offsetof(Encoder, pos_); }

 private:
  std::int64_t count_ = 0;
  double cpr_ = 0;  // counts per revolution the count was taken with
  double pos_ = 0, w_raw_ = 0, w_ = 0;
  LagFactor lag_;  // derived from dt and the smoothing time: not state
};

}  // namespace fbc::drive
