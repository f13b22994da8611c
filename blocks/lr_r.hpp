// LR_R: the algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; lr_r.cpp registers the type.
#pragma once

#include <cmath>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks::lr_r {

enum : int { X, Y, QF };

inline void step(BlockIo& io) {
  const double x = io.lreal(X);
  io.set_real(Y, finite_real(x));
  io.set_bool(QF, !(std::fabs(x) <= kRealMax));  // NaN too: it has no REAL value
}

}  // namespace fbc::blocks::lr_r
