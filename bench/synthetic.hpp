// The synthetic charts of the benchmarks, and the same chart written by hand.
//
// N blocks in one 1 ms group, a repeating pattern of four free blocks, each
// reading the block before it, the adder also the block five back:
//   k % 4 == 0  ADD  Y = y[k-1] + y[k-5]    (0.1 and 0.5 before the first blocks)
//   k % 4 == 1  MUL  Y = y[k-1] · 0.999
//   k % 4 == 2  LIM  Y = y[k-1] limited to ±10
//   k % 4 == 3  PT1  Y = PT1 of y[k-1], T = 10 ms
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "blocks/real_guard.hpp"

namespace fbc::bench {

inline std::string synthetic_xml(std::size_t n) {
  std::string x;
  x.reserve(n * 110 + 400);
  x += "<chart name=\"synthetic\" baseClock=\"1ms\">\n<runtimeGroups><group number=\"1\" sampling=\"1ms\"/>"
       "</runtimeGroups>\n<blocks>\n";
  auto ref = [](std::size_t k) { return "b" + std::to_string(k) + ".Y"; };
  for (std::size_t k = 0; k < n; ++k) {
    const std::string name = "b" + std::to_string(k);
    const std::string prev = k ? "from=\"" + ref(k - 1) + "\"" : "value=\"0.1\"";
    switch (k % 4) {
      case 0:
        x += "<block type=\"ADD\" name=\"" + name + "\"><pin name=\"X1\" " + prev + "/><pin name=\"X2\" " +
             (k >= 5 ? "from=\"" + ref(k - 5) + "\"" : std::string("value=\"0.5\"")) + "/></block>\n";
        break;
      case 1:
        x += "<block type=\"MUL\" name=\"" + name + "\"><pin name=\"X1\" " + prev +
             "/><pin name=\"X2\" value=\"0.999\"/></block>\n";
        break;
      case 2:
        x += "<block type=\"LIM\" name=\"" + name + "\"><pin name=\"X\" " + prev +
             "/><pin name=\"LU\" value=\"10\"/><pin name=\"LL\" value=\"-10\"/></block>\n";
        break;
      default:
        x += "<block type=\"PT1\" name=\"" + name + "\"><pin name=\"X\" " + prev +
             "/><pin name=\"T\" value=\"10ms\"/></block>\n";
    }
  }
  return x + "</blocks>\n</chart>\n";
}

// The same chart as a C++ programmer would write it: float32 throughout, every
// REAL result through the same NaN/INF guard as the blocks, constants folded,
// the outputs nobody reads (LIM's QU/QL) not computed.
class HandChart {
 public:
  explicit HandChart(std::size_t n) : y_(n, 0.0f), pt1_(n / 4 + 1, 0.0f) {}

  // n is a multiple of 4.
  void step() {
    float* y = y_.data();
    float* s = pt1_.data();
    const std::size_t n = y_.size();
    quad(y, s, 0, 0.1f, 0.5f);
    if (n > 4) quad(y, s + 1, 4, y[3], 0.5f);
    for (std::size_t k = 8; k < n; k += 4) quad(y, s + k / 4, k, y[k - 1], y[k - 5]);
  }
  float y(std::size_t k) const { return y_[k]; }

 private:
  // Blocks k ... k+3: ADD(a, b), MUL(·, 0.999), LIM(·, ±10), PT1(·, 10 ms).
  static void quad(float* y, float* s, std::size_t k, float a, float b) {
    constexpr float kPt1 = 0.001f / 0.01f;  // TA / T, as the block computes it in float
    y[k] = finite(a + b);
    y[k + 1] = finite(y[k] * 0.999f);
    const float x = y[k + 1];
    y[k + 2] = x >= 10.0f ? 10.0f : x <= -10.0f ? -10.0f : x;
    *s = finite(*s + kPt1 * (y[k + 2] - *s));
    y[k + 3] = *s;
  }
  static float finite(float v) { return blocks::finite(v); }  // the blocks' own guard
  std::vector<float> y_;
  std::vector<float> pt1_;
};

}  // namespace fbc::bench
