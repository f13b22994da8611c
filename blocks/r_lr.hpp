// R_LR: the algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; r_lr.cpp registers the type.
#pragma once

#include "engine/block_type.hpp"

namespace fbc::blocks::r_lr {

enum : int { X, Y };

inline void step(BlockIo& io) { io.set_lreal(Y, io.real(X)); }

}  // namespace fbc::blocks::r_lr
