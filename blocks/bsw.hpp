// BSW: the algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; bsw.cpp registers the type.
#pragma once

#include "engine/block_type.hpp"

namespace fbc::blocks::bsw {

enum : int { I0, I1, I, Q };

inline void step(BlockIo& io) { io.set_bool(Q, io.boolean(io.boolean(I) ? I1 : I0)); }

}  // namespace fbc::blocks::bsw
