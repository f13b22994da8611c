// RSR: RS flip-flop, reset dominant.
// The algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; rsr.cpp registers the type. Q is kept in the state: a native
// step never reads its own outputs.
#pragma once

#include "engine/block_type.hpp"

namespace fbc::blocks::rsr {

enum : int { S, R, Q, QN };

struct State {
  bool q;
};

inline void reset(BlockIo&, State& s) { s.q = false; }

inline void step(BlockIo& io, State& s) {
  s.q = !io.boolean(R) && (io.boolean(S) || s.q);
  io.set_bool(Q, s.q);
  io.set_bool(QN, !s.q);
}

}  // namespace fbc::blocks::rsr
