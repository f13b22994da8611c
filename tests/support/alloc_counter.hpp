#pragma once
#include <cstddef>

namespace fbc::testing {
// Heap allocations made by this thread since the program started (the test
// binary replaces the global operator new to count them).
std::size_t allocations();
}  // namespace fbc::testing
