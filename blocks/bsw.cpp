// BSW: binary changeover switch (the algorithm is in bsw.hpp).
#include "blocks/bsw.hpp"

namespace fbc::blocks::bsw {
namespace {

const BlockRegistration reg{stateless<step>({
    .name = "BSW",
    .family = "switching",
    .summary = "Binary switch: Q = I0 or I1 by I",
    .algorithm = "Q = I0 while I = 0, Q = I1 while I = 1.",
    .pins = {in("I0", DataType::BOOL, 0, "", "output while I = 0"),
             in("I1", DataType::BOOL, 0, "", "output while I = 1"), in("I", DataType::BOOL, 0, "", "switch setting"),
             out("Q", DataType::BOOL, "", "selected input")},
    .native = {{step, "blocks/bsw.hpp", "fbc::blocks::bsw::step"}},
})};

}  // namespace
}  // namespace fbc::blocks::bsw
