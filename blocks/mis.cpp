// MIS, MIS_I, MIS_D: minimum selector.
#include "blocks/extremum.hpp"

namespace fbc::blocks {
namespace {

const TypedRegistration reg = register_extremum<false>({"MIS", "MIS_I", "MIS_D"});

}  // namespace
}  // namespace fbc::blocks
