// A compiled chart: flat, typed, immutable. Its run state lives in a Context,
// so one compiled chart can be run, reset and swept many times.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/block_type.hpp"
#include "engine/bus_binding.hpp"
#include "engine/diagnostics.hpp"
#include "engine/experiment.hpp"
#include "engine/signals.hpp"

namespace fbc {

struct CompiledBlock {
  std::string name;  // qualified: "load.int1" inside sub-chart "load"
  const BlockType* type = nullptr;
  int group = 0;                // index into CompiledChart::groups
  std::uint32_t pin_begin = 0;  // its connectors' slot indices start here in pin_slots
  std::size_t state_offset = 0;
  SourceLoc loc;
};

struct CompiledGroup {
  int number = 0;
  BusBinding bus = BusBinding::None;  // bound to the PROFIdrive cycle: first (receive) or last (send) at its tick
  std::int64_t sampling_ns = 0;
  std::int64_t period_ticks = 0;       // sampling time in base-clock ticks
  std::vector<std::uint32_t> sequence;  // block indices, in run order
  std::string sampling_param;           // the parameter that sets the sampling time, if any
};

// The order groups due at one tick run in (CompiledChart::groups is in it).
inline bool group_runs_before(const CompiledGroup& a, const CompiledGroup& b) {
  if (bus_place(a.bus) != bus_place(b.bus)) return bus_place(a.bus) < bus_place(b.bus);
  return a.sampling_ns != b.sampling_ns ? a.sampling_ns < b.sampling_ns : a.number < b.number;
}

struct ParamInfo {
  std::string name;  // qualified like blocks
  DataType type = DataType::REAL;
  std::string unit;
  Slot slot;
  double value = 0;  // compiled value (the chart's, or its override)
  std::string doc;
  bool structural = false;  // sets a runtime group's sampling time: changing it takes a recompile
  // Empty when something reads the value; else why nothing does ("nothing reads it ..."):
  // setting it (--set, --vary) would change nothing, so that is an error.
  std::string unread;
};

// A name a user can trace or read: block connectors, interface inputs and outputs, parameters.
struct SignalInfo {
  std::string name;
  Slot slot;
  std::string unit;
};

struct InitialValue {
  Slot slot;
  double value = 0;
};

struct CompiledChart {
  std::string name;
  std::string path;
  std::int64_t base_clock_ns = 0;
  std::vector<CompiledGroup> groups;  // in the order they run within a tick
  std::vector<CompiledBlock> blocks;
  std::vector<std::uint32_t> pin_slots;
  // Per pin, where its type declares no unit: the unit inferred from what it reads or follows
  // (PinSpec::unit_flow), an index into unit_names (0: none). Empty when nothing was inferred.
  std::vector<std::uint16_t> pin_units;
  std::vector<std::string> unit_names;
  std::vector<std::uint8_t> pin_fixed;  // per pin: an input holding a literal nothing writes (FixedInputs)
  std::uint32_t slot_counts[kDataTypeCount] = {};
  std::vector<InitialValue> initial;  // constants, input defaults, output initial values
  std::vector<ParamInfo> params;
  // Sub-chart parameters bound to one of the including chart's (<param name="g" param="G"/>), by
  // qualified name ("s.g" -> "G"): not parameters of their own, so --set and --vary name the other.
  std::vector<std::pair<std::string, std::string>> bound_params;
  // The named signals that are no block connector: parameters, interface inputs and outputs,
  // sub-chart outputs; sorted by name. A block's connectors are not stored one by one (half a
  // million of them in a 100 000-block chart): find_signal and signal_names derive them.
  std::vector<SignalInfo> signals;
  std::vector<std::uint32_t> blocks_by_name;  // block indices, sorted by qualified name
  std::vector<SignalInfo> inputs;     // the top chart's interface inputs
  std::vector<SignalInfo> outputs;    // the top chart's interface outputs
  std::size_t state_size = 0;
  std::optional<ExperimentSpec> experiment;  // the top chart's <experiment>, its signal names checked
  std::vector<std::string> files;            // every chart file it was built from, top first

  // "block.PIN" (qualified: "load.int1.Y"), an interface or parameter name; on equal names the
  // non-connector signal wins. Not for the cyclic path: it builds the name.
  std::optional<SignalInfo> find_signal(std::string_view name) const;
  // Every signal's name, sorted: for listings and did-you-mean hints.
  std::vector<std::string> signal_names() const;
  // The block output that writes slot s (block index, pin index), if one does. A scan: for messages.
  std::optional<std::pair<std::uint32_t, int>> writer_of(Slot s) const;
  const ParamInfo* find_param(std::string_view name) const;
  // A connector's unit: its type's, else the one inferred for it, else none.
  std::string_view pin_unit(const CompiledBlock& b, int pin) const {
    const std::string_view declared = b.type->pins[static_cast<std::size_t>(pin)].unit;
    if (!declared.empty() || pin_units.empty()) return declared;
    return unit_names[pin_units[b.pin_begin + static_cast<std::uint32_t>(pin)]];
  }
  Slot pin_slot(const CompiledBlock& b, int pin) const { return {b.type->pins[pin].type, pin_slots[b.pin_begin + pin]}; }
};

}  // namespace fbc
