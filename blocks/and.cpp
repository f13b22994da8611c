// AND: Q = I1 ∧ I2 ∧ I3 ∧ I4 over four binary inputs (the algorithm is in gate.hpp).
#include "blocks/gate.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{gate_type<and_op>({
    .name = "AND",
    .summary = "AND: Q = I1 ∧ I2 ∧ I3 ∧ I4",
    .algorithm = "Q = 1 if all of I1..I4 are 1. Unused inputs default to 1.",
    .unused = 1,
    .native = "fbc::blocks::gate_step<&fbc::blocks::and_op>",
})};

}  // namespace
}  // namespace fbc::blocks
