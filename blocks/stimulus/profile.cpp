// PROFILE: a piecewise-linear time profile, the setpoint of an experiment.
// Simulation only: a real drive gets its setpoints from outside the chart.
#include <algorithm>
#include <cmath>
#include <limits>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

constexpr int kPoints = 8;
enum : int { N = 0, T1 = 1, Y1 = T1 + kPoints, OUT_Y = Y1 + kPoints, OUT_T };

struct State {
  std::int64_t executions;
};

void reset(BlockIo&, State& s) { s.executions = 0; }

void step(BlockIo& io, State& s) {
  const double t = static_cast<double>(s.executions++) * io.ta_lreal();
  const int n = std::clamp<int>(io.dint(N), 1, kPoints);
  double y = io.real(Y1);
  for (int k = 0; k < n; ++k) {
    const double tk = io.real(T1 + k);
    if (t < tk) {
      if (k > 0) {
        const double t0 = io.real(T1 + k - 1), y0 = io.real(Y1 + k - 1), y1 = io.real(Y1 + k);
        y = tk > t0 ? y0 + (y1 - y0) * (t - t0) / (tk - t0) : y0;
      }
      break;
    }
    y = io.real(Y1 + k);  // at or past point k: hold it until the next one starts
  }
  io.set_real(OUT_Y, finite_real(y));
  io.set_lreal(OUT_T, t);
}

std::vector<PinSpec> pins() {
  static const char* kT[] = {"T1", "T2", "T3", "T4", "T5", "T6", "T7", "T8"};
  static const char* kY[] = {"Y1", "Y2", "Y3", "Y4", "Y5", "Y6", "Y7", "Y8"};
  std::vector<PinSpec> p{in("N", DataType::DINT, 2, "", "number of points used, 1 ... 8").range(1, kPoints)};
  for (int k = 0; k < kPoints; ++k)
    p.push_back(in(kT[k], DataType::REAL, k, "s", "time of point k, ascending").range(0, 1e9));
  for (int k = 0; k < kPoints; ++k) p.push_back(in(kY[k], DataType::REAL, 0, "", "value at point k"));
  p.push_back(out("Y", DataType::REAL, "", "profile value").unit_as("Y1 Y2 Y3 Y4 Y5 Y6 Y7 Y8"));
  p.push_back(out("T", DataType::LREAL, "s", "time since reset"));
  return p;
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "PROFILE",
    .family = "stimulus",
    .summary = "Piecewise-linear time profile (setpoint of an experiment)",
    .algorithm = "t = n·TA for the n-th execution since reset (t = 0 first). Y = Y1 for t < T1; between points k and "
                 "k+1, Y goes linearly from Yk to Yk+1 (a jump where Tk+1 = Tk); Y = YN from TN on. Only the first "
                 "N points count. Time in double, Y in REAL.",
    .pins = pins(),
    .dcc_standard = false,
})};

}  // namespace
}  // namespace fbc::blocks
