// Compiler phase: the units of block outputs that declare none, inferred from what their inputs
// read (PinSpec::unit_flow): ADD of two speeds in rad/s is in rad/s, INT of it with TI = 1 s in
// rad. Traces and plots then group a chart's signals by quantity. An inferred unit is a help,
// never a rule: where inputs disagree, or an inferred unit meets a connector that declares
// another, it is a warning (the block computes with the numbers as they are), not an error.
#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "engine/compiler_phases.hpp"
#include "engine/units.hpp"

namespace fbc::compile_detail {

namespace {

std::uint64_t slot_key(Slot s) { return (static_cast<std::uint64_t>(s.type) << 32) | s.index; }

bool flows(const PinSpec& p) { return p.dir == PinDir::Out && p.unit.empty() && p.unit_flow != UnitFlow::None; }

// "1 rpm = 0.10472 rad/s", or that the two measure different things.
std::string relation(std::string_view a, std::string_view b) {
  if (const auto f = unit_factor(a, b)) return fmt::format("1 {} = {:.6g} {}", a, *f, b);
  return fmt::format("{} and {} measure different quantities", a, b);
}

}  // namespace

void Compiler::infer_units() {
  CompiledChart& c = *out_;
  std::unordered_set<std::uint64_t> flowing;  // slots written by an output whose unit follows its inputs
  for (const auto& b : c.blocks)
    for (std::size_t k = 0; k < b.type->pins.size(); ++k)
      if (flows(b.type->pins[k])) flowing.insert(slot_key(c.pin_slot(b, static_cast<int>(k))));
  if (flowing.empty()) return;

  // Declared units: block outputs, parameters, interface inputs and outputs. A slot a flowing
  // output writes takes the unit inferred for it; what an interface declares for it (a sine's Y
  // wired to an output in rad/s) only where nothing is inferred.
  std::unordered_map<std::uint64_t, std::string> unit_of, declared_at_flowing;
  for (const auto& b : c.blocks)
    for (std::size_t k = 0; k < b.type->pins.size(); ++k)
      if (const PinSpec& p = b.type->pins[k]; p.dir == PinDir::Out && !p.unit.empty())
        unit_of.emplace(slot_key(c.pin_slot(b, static_cast<int>(k))), std::string(p.unit));
  for (const auto& s : c.signals)
    if (!s.unit.empty()) (flowing.count(slot_key(s.slot)) ? declared_at_flowing : unit_of).emplace(slot_key(s.slot), s.unit);
  for (const auto& [slot, unit] : literal_units_) unit_of.emplace(slot_key(slot), unit);
  std::unordered_map<std::uint64_t, double> literal;  // fixed inputs' values, for the time connectors
  for (const auto& iv : c.initial) literal.emplace(slot_key(iv.slot), iv.value);

  auto unit_at = [&](const CompiledBlock& b, int pin) -> std::string_view {
    const auto it = unit_of.find(slot_key(c.pin_slot(b, pin)));
    return it == unit_of.end() ? std::string_view() : std::string_view(it->second);
  };
  // The inputs' distinct units; the output's unit is the one, if there is one.
  auto from_units = [&](const CompiledBlock& b, const PinSpec& p) {
    std::vector<std::pair<std::string_view, std::string_view>> seen;  // (input, unit)
    for_each_name(p.unit_from, [&](std::string_view in) {
      const int j = b.type->pin_index(in);
      if (j < 0) return;
      const std::string_view u = unit_at(b, j);
      if (!u.empty() && std::none_of(seen.begin(), seen.end(), [&](const auto& s) { return s.second == u; }))
        seen.emplace_back(in, u);
    });
    return seen;
  };
  auto at_one_second = [&](const CompiledBlock& b, std::string_view time_pin) {
    const int j = b.type->pin_index(time_pin);
    if (j < 0 || !c.pin_fixed[b.pin_begin + static_cast<std::uint32_t>(j)]) return false;
    const auto it = literal.find(slot_key(c.pin_slot(b, j)));
    return it != literal.end() && it->second == 1000.0;  // time connectors hold ms
  };
  auto infer = [&](const CompiledBlock& b, const PinSpec& p) -> std::string {
    const auto seen = from_units(b, p);
    if (seen.size() != 1) return {};
    const std::string_view u = seen.front().second;
    if (p.unit_flow == UnitFlow::Same || !at_one_second(b, p.unit_time)) return std::string(u);
    const auto scaled = p.unit_flow == UnitFlow::Integral ? unit_times_second(u) : unit_per_second(u);
    return scaled.value_or(std::string());
  };

  // Data flow runs along the run sequences; a few passes settle loops and flows between groups.
  for (int pass = 0; pass < 8; ++pass) {
    bool changed = false;
    for (const auto& g : c.groups)
      for (const std::uint32_t bi : g.sequence) {
        const CompiledBlock& b = c.blocks[bi];
        for (std::size_t k = 0; k < b.type->pins.size(); ++k) {
          const PinSpec& p = b.type->pins[k];
          if (!flows(p)) continue;
          std::string u = infer(b, p);
          const std::uint64_t key = slot_key(c.pin_slot(b, static_cast<int>(k)));
          if (u.empty())
            if (const auto d = declared_at_flowing.find(key); d != declared_at_flowing.end()) u = d->second;
          const auto it = unit_of.find(key);
          if (u.empty() ? it == unit_of.end() : it != unit_of.end() && it->second == u) continue;
          if (u.empty()) unit_of.erase(it);
          else unit_of[key] = std::move(u);
          changed = true;
        }
      }
    if (!changed) break;
  }

  for (const auto& b : c.blocks)
    for (const auto& p : b.type->pins)
      if (flows(p))
        if (const auto seen = from_units(b, p); seen.size() > 1)
          diags_.warning(b.loc, fmt::format("block '{}' ({}): {} is in {} and {} in {} ({}): {} computes with the "
                                            "numbers as they are, so {} has no unit; convert one of them first",
                                            b.name, b.type->name, seen[0].first, seen[0].second, seen[1].first,
                                            seen[1].second, relation(seen[1].second, seen[0].second), b.type->name,
                                            p.name));

  // Per pin: the unit inferred for the slot it reads or writes, where its type declares none.
  c.unit_names = {std::string()};
  c.pin_units.assign(c.pin_slots.size(), 0);
  for (const auto& b : c.blocks)
    for (std::size_t k = 0; k < b.type->pins.size(); ++k) {
      const PinSpec& p = b.type->pins[k];
      const int pin = static_cast<int>(k);
      const std::string_view u = unit_at(b, pin);
      if (u.empty()) continue;
      if (!p.unit.empty()) {
        // A declared input reading an inferred unit: bind checked only declared ones.
        const PinBinding* pb = pin_binding_[b.pin_begin + k];
        if (p.dir == PinDir::In && pb && u != p.unit && flowing.count(slot_key(c.pin_slot(b, pin))))
          diags_.warning(pb->source.loc, fmt::format("{}.{} ({}): '{}' is in {} (as its inputs are), where {} takes {} "
                                                     "({}); convert it first",
                                                     b.name, p.name, b.type->name, pb->source.text, u, p.name, p.unit,
                                                     relation(u, p.unit)));
        continue;
      }
      auto at = std::find(c.unit_names.begin(), c.unit_names.end(), u);
      if (at == c.unit_names.end()) {
        if (c.unit_names.size() > 0xFFFF) continue;
        at = c.unit_names.insert(c.unit_names.end(), std::string(u));
      }
      c.pin_units[b.pin_begin + k] = static_cast<std::uint16_t>(at - c.unit_names.begin());
    }
  // Interface outputs (and sub-charts' outputs) that declare no unit show the inferred one.
  for (auto* list : {&c.signals, &c.outputs})
    for (auto& s : *list)
      if (s.unit.empty())
        if (const auto it = unit_of.find(slot_key(s.slot)); it != unit_of.end()) s.unit = it->second;
}

}  // namespace fbc::compile_detail
