// OR: Q = I1 ∨ I2 ∨ I3 ∨ I4 over four binary inputs.
#include "blocks/gate.hpp"

namespace fbc::blocks {
namespace {

bool op(int ones) { return ones > 0; }

const BlockRegistration reg{gate_type<op>({
    .name = "OR",
    .summary = "OR: Q = I1 ∨ I2 ∨ I3 ∨ I4",
    .algorithm = "Q = 1 if any of I1..I4 is 1. Unused inputs default to 0.",
    .unused = 0,
})};

}  // namespace
}  // namespace fbc::blocks
