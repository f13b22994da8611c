// NOT: inverter (the algorithm is in not.hpp).
#include "blocks/not.hpp"

namespace fbc::blocks::inverter {
namespace {

const BlockRegistration reg{stateless<step>({
    .name = "NOT",
    .family = "logic",
    .summary = "Inverter: Q = NOT I",
    .algorithm = "Q = 1 if I = 0, Q = 0 if I = 1.",
    .pins = {in("I", DataType::BOOL, 0, "", "input"), out("Q", DataType::BOOL, "", "inverted input", 1)},
    .native = {{step, "blocks/not.hpp", "fbc::blocks::inverter::step"}},
})};

}  // namespace
}  // namespace fbc::blocks::inverter
