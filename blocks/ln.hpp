// LN: natural logarithm.
// The algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; ln.cpp registers the type.
#pragma once

#include <cmath>
#include <limits>

#include "blocks/unary.hpp"

namespace fbc::blocks::ln {

enum : int { X, Y, QF };

inline void step(BlockIo& io) {
  const float x = io.real(X);
  const bool bad = !(x > 0.0f);
  // opaque (blocks/unary.hpp): natively compiled, the logarithm of a literal is the C library's logf
  // too, as the interpreter's, not the compiler's own folding.
  io.set_real(Y, bad ? -std::numeric_limits<float>::max() : std::log(opaque(x)));
  io.set_bool(QF, bad);
}

}  // namespace fbc::blocks::ln
