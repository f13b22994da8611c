// Output writes of the drive/plant blocks: never NaN or INF, on REAL and LREAL.
#pragma once

#include "blocks/drive/numerics.hpp"
#include "engine/block_type.hpp"

namespace fbc::drive {

inline void put_lreal(const BlockIo& io, int pin, double v) { io.set_lreal(pin, to_lreal(v)); }
inline void put_real(const BlockIo& io, int pin, double v) { io.set_real(pin, to_real(v)); }

}  // namespace fbc::drive
