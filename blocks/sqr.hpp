// SQR: square root, 0 for a negative input.
// The algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; sqr.cpp registers the type.
#pragma once

#include <cmath>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks::sqr {

enum : int { X, Y };

inline void step(BlockIo& io) {
  const float x = io.real(X);
  io.set_real(Y, x > 0.0f ? std::sqrt(x) : 0.0f);
}

}  // namespace fbc::blocks::sqr
