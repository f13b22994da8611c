// AND, OR, XOR: binary gates over four inputs I1..I4 with output Q.
// The algorithm, inline so that natively compiled charts (engine/native.hpp)
// inline it too; and.cpp, or.cpp, xor.cpp register the types.
#pragma once

#include "engine/block_type.hpp"

namespace fbc::blocks {

// Op gets how many of I1..I4 are 1.
template <bool (*Op)(int)> void gate_step(BlockIo& io) {
  int ones = 0;
  for (int k = 0; k < 4; ++k) ones += io.boolean(k) ? 1 : 0;
  io.set_bool(4, Op(ones));
}

// The gates' operations, named so that native code names them too ("fbc::blocks::gate_step<&fbc::blocks::and_op>").
inline bool and_op(int ones) { return ones == 4; }
inline bool or_op(int ones) { return ones > 0; }
inline bool xor_op(int ones) { return ones % 2 == 1; }

struct GateText {
  std::string_view name, summary, algorithm;
  double unused;            // default of the inputs: the value that does not change Q
  std::string_view native;  // gate_step<Op>'s qualified name, for native code
};

template <bool (*Op)(int)> BlockType gate_type(const GateText& t) {
  BlockType b = stateless<gate_step<Op>>({
      .name = t.name,
      .family = "logic",
      .summary = t.summary,
      .algorithm = t.algorithm,
      .pins = {in("I1", DataType::BOOL, t.unused, "", "input 1"), in("I2", DataType::BOOL, t.unused, "", "input 2"),
               in("I3", DataType::BOOL, t.unused, "", "input 3"), in("I4", DataType::BOOL, t.unused, "", "input 4"),
               out("Q", DataType::BOOL, "", "output")},
  });
  b.native = {{gate_step<Op>, "blocks/gate.hpp", t.native}};
  return b;
}

}  // namespace fbc::blocks
