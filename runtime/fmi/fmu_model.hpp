// A compiled chart as an FMI 2.0 co-simulation FMU shows it: its variables with their value
// references, and the FMU's GUID. One definition for the export, which writes
// modelDescription.xml from it, and for the FMU's binary, which maps the host's value references
// back to the chart's slots from it: the two cannot disagree.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/context.hpp"
#include "engine/model.hpp"

namespace fbc::fmi {

enum class FmiType { Real, Integer, Boolean };

struct FmuVariable {
  std::string name;         // the chart's: an interface input or output, a parameter, a traced signal
  unsigned vr = 0;          // value reference: its place in the list, from 1
  const char* causality;    // "input", "output", "parameter", "local"
  const char* variability;  // "discrete" (inputs, outputs, locals), "tunable" (parameters)
  FmiType type = FmiType::Real;
  Slot slot;
  std::string unit;         // SI or the chart's own unit; empty for none
  double start = 0;         // after reset
  std::string description;
  int param = -1;           // a parameter: its index in CompiledChart::params
};

// The FMU's variables: the interface inputs, then the outputs, then every parameter something
// reads and that can change while the chart runs (a sampling time cannot: it is left out), then
// the signals named in `locals`. `ctx` is freshly reset: its values are the start values.
// Requires: every name in `locals` is one of the chart's signals. A signal whose type FMI 2.0
// has no type for (UDINT, beyond an fmi2Integer) is not listed and its name is added to
// `skipped` with the reason.
std::vector<FmuVariable> fmu_variables(const Context& ctx, const std::vector<std::string>& locals,
                                       std::vector<std::string>* skipped);

// The GUID of an FMU of these chart files (name relative to the top chart's folder, contents),
// in order: "{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}" from their SHA-256 and fbchart's version. The
// binary computes it again from its resources, so an FMU whose chart was changed is refused.
std::string fmu_guid(const std::vector<std::pair<std::string, std::string>>& files);

// Every file the loader reads for `doc` (its sub-charts, the files that replace them, an
// experiment's real= chart), the top first, each once: what an FMU's resources/ must hold.
void chart_files_of(const ChartDoc& doc, std::vector<std::string>& out);

// The fbchart resources file that names the top chart (relative to resources/) and the traced
// locals, one per line after it.
inline constexpr const char* kTopChartFile = "fbchart-chart.txt";

}  // namespace fbc::fmi
