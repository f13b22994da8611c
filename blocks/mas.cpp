// MAS, MAS_I, MAS_D: maximum selector (the algorithm is in extremum.hpp).
#include "blocks/extremum.hpp"

namespace fbc::blocks {
namespace {

const TypedRegistration reg = register_extremum<true>({"MAS", "MAS_I", "MAS_D"});

}  // namespace
}  // namespace fbc::blocks
