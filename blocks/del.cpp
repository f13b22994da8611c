// DEL: dead time of N cycles.
#include <algorithm>
#include <array>

#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { X, N, Y };
constexpr int kMaxCycles = 128;  // the run state is fixed-size plain memory

struct State {
  std::array<float, kMaxCycles + 1> buf;  // ring of the last kMaxCycles + 1 inputs
  int pos;
};

void reset(BlockIo&, State& s) { s = {}; }

void step(BlockIo& io, State& s) {
  constexpr int kSize = kMaxCycles + 1;
  s.pos = (s.pos + 1) % kSize;
  s.buf[static_cast<std::size_t>(s.pos)] = io.real(X);
  const int n = std::clamp<int>(io.int16(N), 0, kMaxCycles);
  io.set_real(Y, s.buf[static_cast<std::size_t>((s.pos - n + kSize) % kSize)]);
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "DEL",
    .family = "closed-loop",
    .summary = "Dead time: Y(n) = X(n - N)",
    .algorithm = "Y(n) = X(n - N), N in cycles of TA (dead time N·TA s), 0 <= N <= 128 (N is clamped); N = 0 "
                 "passes X through. The inputs before reset count as 0. Assumption (no public text): the "
                 "connector N and its maximum.",
    .pins = {in("X", DataType::REAL, 0, "", "input"),
             in("N", DataType::INT, 1, "", "dead time in cycles of TA").range(0, kMaxCycles),
             out("Y", DataType::REAL, "", "delayed input")},
    .states = {{"buf", offsetof(State, buf), DataType::REAL, kMaxCycles + 1}},
})};

}  // namespace
}  // namespace fbc::blocks
