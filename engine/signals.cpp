#include "engine/signals.hpp"

#include <algorithm>

namespace fbc {

SignalMemory::SignalMemory(const std::uint32_t (&counts)[kDataTypeCount])
    : b_(counts[0]), i_(counts[1]), d_(counts[2]), r_(counts[3]), lr_(counts[4]) {
  arrays_ = {b_.data(), i_.data(), d_.data(), r_.data(), lr_.data()};
}

void SignalMemory::set(Slot s, double v) {
  switch (s.type) {
    case DataType::BOOL: b_[s.index] = v != 0 ? 1 : 0; break;
    case DataType::INT: i_[s.index] = static_cast<std::int16_t>(v); break;
    case DataType::DINT: d_[s.index] = static_cast<std::int32_t>(v); break;
    case DataType::REAL: r_[s.index] = static_cast<float>(v); break;
    case DataType::LREAL: lr_[s.index] = v; break;
  }
}

void* value_address(const SignalArrays& a, Slot s) {
  switch (s.type) {
    case DataType::BOOL: return a.b + s.index;
    case DataType::INT: return a.i + s.index;
    case DataType::DINT: return a.d + s.index;
    case DataType::REAL: return a.r + s.index;
    case DataType::LREAL: return a.lr + s.index;
  }
  return nullptr;
}

void SignalMemory::assign(const SignalMemory& o) {
  std::copy(o.b_.begin(), o.b_.end(), b_.begin());
  std::copy(o.i_.begin(), o.i_.end(), i_.begin());
  std::copy(o.d_.begin(), o.d_.end(), d_.begin());
  std::copy(o.r_.begin(), o.r_.end(), r_.begin());
  std::copy(o.lr_.begin(), o.lr_.end(), lr_.begin());
}

}  // namespace fbc
