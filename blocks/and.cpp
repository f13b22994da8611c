// AND: Q = I1 ∧ I2 ∧ I3 ∧ I4 over four binary inputs.
#include "blocks/gate.hpp"

namespace fbc::blocks {
namespace {

bool op(int ones) { return ones == 4; }

const BlockRegistration reg{gate_type<op>({
    .name = "AND",
    .summary = "AND: Q = I1 ∧ I2 ∧ I3 ∧ I4",
    .algorithm = "Q = 1 if all of I1..I4 are 1. Unused inputs default to 1.",
    .unused = 1,
})};

}  // namespace
}  // namespace fbc::blocks
