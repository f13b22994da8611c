// NOT: the algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; not.cpp registers the type.
#pragma once

#include "engine/block_type.hpp"

namespace fbc::blocks::inverter {

enum : int { I, Q };

inline void step(BlockIo& io) { io.set_bool(Q, !io.boolean(I)); }

}  // namespace fbc::blocks::inverter
