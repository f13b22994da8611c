// NOT: inverter.
#include "engine/block_type.hpp"

namespace fbc::blocks {
namespace {

enum : int { I, Q };

void step(BlockIo& io) { io.set_bool(Q, !io.boolean(I)); }

const BlockRegistration reg{stateless<step>({
    .name = "NOT",
    .family = "logic",
    .summary = "Inverter: Q = NOT I",
    .algorithm = "Q = 1 if I = 0, Q = 0 if I = 1.",
    .pins = {in("I", DataType::BOOL, 0, "", "input"), out("Q", DataType::BOOL, "", "inverted input", 1)},
})};

}  // namespace
}  // namespace fbc::blocks
