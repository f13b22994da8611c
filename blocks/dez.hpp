// DEZ: dead zone.
// The algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; dez.cpp registers the type.
#pragma once

#include <algorithm>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks::dez {

enum : int { X, TH, Y };

inline void step(BlockIo& io) {
  const float x = io.real(X);
  const float th = std::max(io.real(TH), 0.0f);
  io.set_real(Y, x > th ? x - th : x < -th ? x + th : 0.0f);
}

}  // namespace fbc::blocks::dez
