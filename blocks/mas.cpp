// MAS, MAS_I, MAS_D: maximum selector.
#include "blocks/extremum.hpp"

namespace fbc::blocks {
namespace {

const TypedRegistration reg = register_extremum<true>({"MAS", "MAS_I", "MAS_D"});

}  // namespace
}  // namespace fbc::blocks
