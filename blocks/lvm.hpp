// LVM: double-sided limit monitor with hysteresis.
// The algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; lvm.cpp registers the type.
#pragma once

#include <algorithm>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks::lvm {

enum : int { X, M, L, HY, QU, QM, QL };

struct State {
  bool qu, ql;
};

inline void reset(BlockIo&, State& s) { s = {}; }

inline void step(BlockIo& io, State& s) {
  const float x = io.real(X), m = io.real(M), hy = std::max(io.real(HY), 0.0f);
  const float upper = finite(m + io.real(L)), lower = finite(m - io.real(L));
  s.qu = s.qu ? x > upper - hy : x > upper;
  s.ql = s.ql ? x < lower + hy : x < lower;
  io.set_bool(QU, s.qu);
  io.set_bool(QL, s.ql);
  io.set_bool(QM, !s.qu && !s.ql);
}

}  // namespace fbc::blocks::lvm
