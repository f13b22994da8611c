// Signal memory: one flat array per data type. Blocks read and write it by index.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/types.hpp"

namespace fbc {

// Where a signal lives: its type picks the array, index the element.
struct Slot {
  DataType type = DataType::REAL;
  std::uint32_t index = 0;
  friend bool operator==(const Slot&, const Slot&) = default;
};

// Raw base pointers of the typed arrays, what the cyclic path works with.
struct SignalArrays {
  std::uint8_t* b = nullptr;
  std::int16_t* i = nullptr;
  std::int32_t* d = nullptr;
  float* r = nullptr;
  double* lr = nullptr;
};

// Where a signal's value lives, as BlockIo takes its connectors.
void* value_address(const SignalArrays& a, Slot s);

// Owning storage; sizes are fixed at construction, so the base pointers stay valid.
class SignalMemory {
 public:
  SignalMemory() = default;
  explicit SignalMemory(const std::uint32_t (&counts)[kDataTypeCount]);
  SignalMemory(const SignalMemory&) = delete;
  SignalMemory& operator=(const SignalMemory&) = delete;

  const SignalArrays& arrays() const { return arrays_; }
  // Any type, widened to double (exact for all five). Inline: a trace reads a few every row.
  double get(Slot s) const {
    switch (s.type) {
      case DataType::BOOL: return b_[s.index];
      case DataType::INT: return i_[s.index];
      case DataType::DINT: return d_[s.index];
      case DataType::REAL: return r_[s.index];
      case DataType::LREAL: return lr_[s.index];
    }
    return 0;
  }
  void set(Slot s, double v); // caller has range-checked v for the slot's type
  // Every value from o, which has the same sizes; the base pointers stay.
  void assign(const SignalMemory& o);

 private:
  std::vector<std::uint8_t> b_;
  std::vector<std::int16_t> i_;
  std::vector<std::int32_t> d_;
  std::vector<float> r_;
  std::vector<double> lr_;
  SignalArrays arrays_;
};

}  // namespace fbc
