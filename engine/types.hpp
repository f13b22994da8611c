// Data types of chart signals, as DCC has them.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace fbc {

// REAL is IEEE 32-bit float as on the converter; LREAL is 64-bit.
enum class DataType : std::uint8_t { BOOL, INT, DINT, REAL, LREAL };
inline constexpr int kDataTypeCount = 5;

std::string_view type_name(DataType t);
std::optional<DataType> parse_type(std::string_view s);

// The C++ type that holds a signal of each DataType.
template <DataType T> struct cpp_type;
template <> struct cpp_type<DataType::BOOL> { using type = std::uint8_t; };
template <> struct cpp_type<DataType::INT> { using type = std::int16_t; };
template <> struct cpp_type<DataType::DINT> { using type = std::int32_t; };
template <> struct cpp_type<DataType::REAL> { using type = float; };
template <> struct cpp_type<DataType::LREAL> { using type = double; };

// Value range of a type, for checking literals (BOOL: 0..1).
double type_min(DataType t);
double type_max(DataType t);
bool is_integer(DataType t);

}  // namespace fbc
