// DFR: D flip-flop, reset dominant.
// The algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; dfr.cpp registers the type. Q and the previous I are kept in
// the state: a native step never reads its own outputs.
#pragma once

#include "engine/block_type.hpp"

namespace fbc::blocks::dfr {

enum : int { I, D, S, R, Q, QN };

struct State {
  bool q;
  bool i;  // I in the previous cycle, for the rising edge
};

inline void reset(BlockIo&, State& s) { s = {}; }

inline void step(BlockIo& io, State& s) {
  const bool i = io.boolean(I);
  if (io.boolean(R)) s.q = false;
  else if (io.boolean(S)) s.q = true;
  else if (i && !s.i) s.q = io.boolean(D);
  s.i = i;
  io.set_bool(Q, s.q);
  io.set_bool(QN, !s.q);
}

}  // namespace fbc::blocks::dfr
