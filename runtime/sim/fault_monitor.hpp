// Watches a run for numeric faults after every tick: a plant model raising its
// FAULT output (divergence, a clamped speed, a parameter outside the model),
// or a non-finite output of a block outside DCC's free blocks. Free blocks
// need no watch: none ever yields NaN or INF (tests/blocks, the registry test).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/compiled_chart.hpp"
#include "engine/context.hpp"

namespace fbc {

class FaultMonitor {
 public:
  explicit FaultMonitor(const CompiledChart& c);

  // After a step: what went wrong in the tick just executed, naming the block,
  // the signal and the simulated time; nullopt while all is well. That path
  // reads the watched slots only: no formatting, no allocation.
  std::optional<std::string> check(const Context& ctx) const {
    const SignalArrays& a = ctx.arrays();
    bool bad = false;
    for (const Slot& s : flags_) bad |= a.b[s.index] != 0;
    for (const std::uint32_t k : reals_) bad |= !std::isfinite(a.r[k]);
    for (const std::uint32_t k : lreals_) bad |= !std::isfinite(a.lr[k]);
    if (!bad) [[likely]] return std::nullopt;
    return report(ctx);
  }

  std::size_t watched() const { return flags_.size() + reals_.size() + lreals_.size(); }

 private:
  std::string report(const Context& ctx) const;
  std::string describe(Slot s) const;
  const CompiledChart& chart_;
  std::vector<Slot> flags_;
  std::vector<std::uint32_t> reals_, lreals_;
};

}  // namespace fbc
