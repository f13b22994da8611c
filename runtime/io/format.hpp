// How fbchart writes numbers and times in its outputs, so a trace, a sheet and
// a message say a value the same way.
#pragma once

#include <cstdint>
#include <string>

#include "engine/compiled_chart.hpp"

namespace fbc {

// Exact decimal seconds of a span: 125000 ns -> "0.000125".
std::string format_seconds(std::int64_t ns);

// A value as the converter holds it: REAL with float precision, integers as integers.
std::string format_value(double v, DataType t);

// The same, appended to `out` without a string of their own.
void append_seconds(std::string& out, std::int64_t ns);
void append_value(std::string& out, double v, DataType t);

// The same, written at `p`, returning the end: at most kMaxNumberChars each
// (a trace's rows are put together in a buffer and appended a block at a time).
inline constexpr std::size_t kMaxNumberChars = 32;
char* put_seconds(char* p, std::int64_t ns);
char* put_value(char* p, double v, DataType t);

// "group 2 (4 ms)"
std::string group_label(const CompiledGroup& g);

}  // namespace fbc
