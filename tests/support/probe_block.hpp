#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fbc::testing {

struct ProbeLog {
  std::array<std::int32_t, 4096> ids{};
  std::size_t size = 0;
  void clear() { size = 0; }
  std::vector<std::int32_t> list() const { return {ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(size)}; }
};

ProbeLog& probe_log();

}  // namespace fbc::testing
