// OR: Q = I1 ∨ I2 ∨ I3 ∨ I4 over four binary inputs (the algorithm is in gate.hpp).
#include "blocks/gate.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{gate_type<or_op>({
    .name = "OR",
    .summary = "OR: Q = I1 ∨ I2 ∨ I3 ∨ I4",
    .algorithm = "Q = 1 if any of I1..I4 is 1. Unused inputs default to 0.",
    .unused = 0,
    .native = "fbc::blocks::gate_step<&fbc::blocks::or_op>",
})};

}  // namespace
}  // namespace fbc::blocks
