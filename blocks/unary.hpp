// The one-input REAL function blocks (SIN, COS, EXP ...): X in, Y = f(X) out,
// computed in float32 and kept finite.
#pragma once

#include <cmath>

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {

template <float (*F)(float)> void unary_step(BlockIo& io) { io.set_real(1, finite(F(io.real(0)))); }

// `x`, as a value the compiler cannot see into: natively compiled, sin of a
// literal would otherwise be folded at build time by the compiler's own sine
// (correctly rounded), where the interpreter calls the C library's; through
// this both call the same function, and get the same bits.
inline float opaque(float x) {
  asm("" : "+m"(x));
  return x;
}

// The functions, named so that native code names them too ("fbc::blocks::unary_step<&fbc::blocks::sin_f>").
inline float sin_f(float x) { return std::sin(opaque(x)); }
inline float cos_f(float x) { return std::cos(opaque(x)); }
inline float tan_f(float x) { return std::tan(opaque(x)); }
inline float atan_f(float x) { return std::atan(opaque(x)); }
inline float exp_f(float x) { return std::exp(opaque(x)); }

struct UnaryText {
  std::string_view name, summary, algorithm;
  std::string_view x_unit, x_doc, y_unit, y_doc;
  std::string_view native;  // unary_step<F>'s qualified name, for native code
};

template <float (*F)(float)> BlockType unary_type(const UnaryText& t) {
  BlockType b = stateless<unary_step<F>>({
      .name = t.name,
      .family = "trigonometric",
      .summary = t.summary,
      .algorithm = t.algorithm,
      .pins = {in("X", DataType::REAL, 0, t.x_unit, t.x_doc), out("Y", DataType::REAL, t.y_unit, t.y_doc)},
  });
  b.native = {{unary_step<F>, "blocks/unary.hpp", t.native}};
  return b;
}

}  // namespace fbc::blocks
