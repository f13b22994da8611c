// The one-input REAL function blocks (SIN, COS, EXP ...): X in, Y = f(X) out,
// computed in float32 and kept finite.
#pragma once

#include "blocks/real_guard.hpp"
#include "engine/block_type.hpp"

namespace fbc::blocks {

template <float (*F)(float)> void unary_step(BlockIo& io) { io.set_real(1, finite(F(io.real(0)))); }

struct UnaryText {
  std::string_view name, summary, algorithm;
  std::string_view x_unit, x_doc, y_unit, y_doc;
};

template <float (*F)(float)> BlockType unary_type(const UnaryText& t) {
  return stateless<unary_step<F>>({
      .name = t.name,
      .family = "trigonometric",
      .summary = t.summary,
      .algorithm = t.algorithm,
      .pins = {in("X", DataType::REAL, 0, t.x_unit, t.x_doc), out("Y", DataType::REAL, t.y_unit, t.y_doc)},
  });
}

}  // namespace fbc::blocks
