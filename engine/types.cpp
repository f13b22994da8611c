#include "engine/types.hpp"

#include <array>
#include <limits>

namespace fbc {

namespace {
constexpr std::array<std::string_view, kDataTypeCount> kNames = {"BOOL", "INT", "DINT", "REAL", "LREAL"};
}

std::string_view type_name(DataType t) { return kNames[static_cast<int>(t)]; }

std::optional<DataType> parse_type(std::string_view s) {
  for (int i = 0; i < kDataTypeCount; ++i)
    if (kNames[i] == s) return static_cast<DataType>(i);
  return std::nullopt;
}

double type_min(DataType t) {
  switch (t) {
    case DataType::BOOL: return 0;
    case DataType::INT: return std::numeric_limits<std::int16_t>::min();
    case DataType::DINT: return std::numeric_limits<std::int32_t>::min();
    case DataType::REAL: return -std::numeric_limits<float>::max();
    case DataType::LREAL: return -std::numeric_limits<double>::max();
  }
  return 0;
}

double type_max(DataType t) {
  switch (t) {
    case DataType::BOOL: return 1;
    case DataType::INT: return std::numeric_limits<std::int16_t>::max();
    case DataType::DINT: return std::numeric_limits<std::int32_t>::max();
    case DataType::REAL: return std::numeric_limits<float>::max();
    case DataType::LREAL: return std::numeric_limits<double>::max();
  }
  return 0;
}

bool is_integer(DataType t) { return t == DataType::BOOL || t == DataType::INT || t == DataType::DINT; }

}  // namespace fbc
