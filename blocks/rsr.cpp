// RSR: RS flip-flop, reset dominant.
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { S, R, Q, QN };

struct State {
  bool q;
};

void reset(BlockIo&, State& s) { s.q = false; }

void step(BlockIo& io, State& s) {
  s.q = !io.boolean(R) && (io.boolean(S) || s.q);
  io.set_bool(Q, s.q);
  io.set_bool(QN, !s.q);
}

const BlockRegistration reg{with_state<State, reset, step>({
    .name = "RSR",
    .family = "logic",
    .summary = "RS flip-flop, reset dominant",
    .algorithm = "R = 1: Q = 0; else S = 1: Q = 1; else Q holds. QN = NOT Q. Q = 0 after reset.",
    .pins = {in("S", DataType::BOOL, 0, "", "set"), in("R", DataType::BOOL, 0, "", "reset (dominant)"),
             out("Q", DataType::BOOL, "", "output"), out("QN", DataType::BOOL, "", "inverted output", 1)},
})};

}  // namespace
}  // namespace fbc::blocks
