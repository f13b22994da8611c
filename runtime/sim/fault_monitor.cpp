#include "runtime/sim/fault_monitor.hpp"

#include <cmath>

#include <fmt/format.h>

#include "runtime/io/format.hpp"

namespace fbc {

FaultMonitor::FaultMonitor(const CompiledChart& c) : chart_(c) {
  for (const auto& b : c.blocks) {
    if (b.type->dcc_standard) continue;
    for (std::size_t k = 0; k < b.type->pins.size(); ++k) {
      const PinSpec& p = b.type->pins[k];
      if (p.dir != PinDir::Out) continue;
      const Slot s = c.pin_slot(b, static_cast<int>(k));
      // By convention a plant model's BOOL output FAULT latches when it diverges (docs/plant.md).
      if (b.type->plant && p.name == "FAULT" && p.type == DataType::BOOL) flags_.push_back(s);
      if (p.type == DataType::REAL) reals_.push_back(s.index);
      if (p.type == DataType::LREAL) lreals_.push_back(s.index);
    }
  }
}

std::string FaultMonitor::describe(Slot s) const {
  if (const auto w = chart_.writer_of(s)) {
    const CompiledBlock& b = chart_.blocks[w->first];
    return fmt::format("{}.{} ({})", b.name, b.type->pins[static_cast<std::size_t>(w->second)].name, b.type->name);
  }
  for (const auto& sg : chart_.signals)
    if (sg.slot == s) return sg.name;
  return fmt::format("signal {}#{}", type_name(s.type), s.index);
}

std::string FaultMonitor::report(const Context& ctx) const {
  const SignalArrays& a = ctx.arrays();
  const std::string at = format_seconds((ctx.tick() - 1) * chart_.base_clock_ns);
  const auto bad = [](double v) { return std::isnan(v) ? "NaN" : v > 0 ? "+INF" : "-INF"; };
  for (const std::uint32_t k : reals_)
    if (!std::isfinite(a.r[k]))
      return fmt::format("numeric fault at t = {} s: {} is {}", at, describe({DataType::REAL, k}), bad(a.r[k]));
  for (const std::uint32_t k : lreals_)
    if (!std::isfinite(a.lr[k]))
      return fmt::format("numeric fault at t = {} s: {} is {}", at, describe({DataType::LREAL, k}), bad(a.lr[k]));
  for (const Slot& s : flags_)
    if (a.b[s.index])
      return fmt::format("numeric fault at t = {} s: {} is set: the plant model diverged, left its range or was "
                         "given a parameter outside it (see docs/plant.md)",
                         at, describe(s));
  return {};
}

}  // namespace fbc
