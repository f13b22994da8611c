// DEL: dead time of N cycles.
// The algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; del.cpp registers the type.
#pragma once

#include <algorithm>
#include <array>

#include "engine/block_type.hpp"

namespace fbc::blocks::del {

enum : int { X, N, Y };
inline constexpr int kMaxCycles = 128;  // the run state is fixed-size plain memory

struct State {
  std::array<float, kMaxCycles + 1> buf;  // ring of the last kMaxCycles + 1 inputs
  int pos;
};

inline void reset(BlockIo&, State& s) { s = {}; }

inline void step(BlockIo& io, State& s) {
  constexpr int kSize = kMaxCycles + 1;
  s.pos = (s.pos + 1) % kSize;
  s.buf[static_cast<std::size_t>(s.pos)] = io.real(X);
  const int n = std::clamp<int>(io.int16(N), 0, kMaxCycles);
  io.set_real(Y, s.buf[static_cast<std::size_t>((s.pos - n + kSize) % kSize)]);
}

}  // namespace fbc::blocks::del
