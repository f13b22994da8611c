// XOR: Q = I1 ⊕ I2 ⊕ I3 ⊕ I4 over four binary inputs (the algorithm is in gate.hpp).
#include "blocks/gate.hpp"

namespace fbc::blocks {
namespace {

const BlockRegistration reg{gate_type<xor_op>({
    .name = "XOR",
    .summary = "Exclusive OR: Q = I1 ⊕ I2 ⊕ I3 ⊕ I4",
    .algorithm = "Q = 1 if an odd number of I1..I4 is 1 (for two inputs: exactly one). Unused inputs default "
                 "to 0. Assumption: more than two inputs chain (parity).",
    .unused = 0,
    .native = "fbc::blocks::gate_step<&fbc::blocks::xor_op>",
})};

}  // namespace
}  // namespace fbc::blocks
