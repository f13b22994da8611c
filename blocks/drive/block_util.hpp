// Output writes of the drive/plant blocks: never NaN or INF, on REAL and LREAL.
#pragma once

#include <cstddef>
#include <initializer_list>
#include <stdexcept>
#include <string_view>
#include <vector>

#include "blocks/drive/numerics.hpp"
#include "engine/block_type.hpp"

namespace fbc::drive {

inline void put_lreal(const BlockIo& io, int pin, double v) { io.set_lreal(pin, to_lreal(v)); }
inline void put_real(const BlockIo& io, int pin, double v) { io.set_real(pin, to_real(v)); }

// Declares consecutive doubles of a model's state, one name each, starting at
// offset in the block's State (BlockType::states). The count must be the model's kReals.
inline void add_lreal_states(std::vector<StateVar>& v, std::size_t offset, std::size_t count,
                             std::initializer_list<std::string_view> names) {
  if (names.size() != count) throw std::logic_error("add_lreal_states: one name per state value");
  for (std::string_view n : names) {
    v.push_back({n, offset, DataType::LREAL, 1});
    offset += sizeof(double);
  }
}

}  // namespace fbc::drive
