// DFR: D flip-flop, reset dominant.
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { I, D, S, R, Q, QN };

struct State {
  bool q;
  bool i;  // I in the previous cycle, for the rising edge
};

void reset(BlockIo&, State& s) { s = {}; }

void step(BlockIo& io, State& s) {
  const bool i = io.boolean(I);
  if (io.boolean(R)) s.q = false;
  else if (io.boolean(S)) s.q = true;
  else if (i && !s.i) s.q = io.boolean(D);
  s.i = i;
  io.set_bool(Q, s.q);
  io.set_bool(QN, !s.q);
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "DFR",
    .family = "logic",
    .summary = "D flip-flop, reset dominant: Q takes D on a rising edge of I",
    .algorithm = "R = 1: Q = 0; else S = 1: Q = 1; else on a rising edge of I (0 in the previous cycle, 1 now) "
                 "Q = D; otherwise Q holds. QN = NOT Q. Q = 0 and I(-1) = 0 after reset, so I = 1 in the first "
                 "cycle is an edge. Assumption: the connector names and order (I, D, S, R) follow the SINAMICS "
                 "free function block DFR as we recall it; no public text was found.",
    .pins = {in("I", DataType::BOOL, 0, "", "clock: D is stored on its rising edge"),
             in("D", DataType::BOOL, 0, "", "data input"), in("S", DataType::BOOL, 0, "", "set"),
             in("R", DataType::BOOL, 0, "", "reset (dominant)"), out("Q", DataType::BOOL, "", "output"),
             out("QN", DataType::BOOL, "", "inverted output", 1)},
})};

}  // namespace
}  // namespace fbc::blocks
