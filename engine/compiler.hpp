// Turns a ChartDoc into a CompiledChart: flattens sub-charts, resolves and
// type-checks every connection, fixes the run sequence and reports feedback.
#pragma once

#include <map>
#include <memory>
#include <string>

#include "engine/compiled_chart.hpp"
#include "engine/diagnostics.hpp"
#include "engine/model.hpp"

namespace fbc {

struct CompileOptions {
  // Parameter values that replace the chart's ("Jem" -> "0.0336", "load.Jem" -> "3.4e-2"), as --set gives them.
  std::map<std::string, std::string> overrides;
  // Data-flow ordering of every runtime group, whatever the chart says.
  bool dataflow = false;
  // Warnings (feedback loops) are errors.
  bool strict = false;
};

// Null when there are errors; every error and warning is in diags.
std::shared_ptr<const CompiledChart> compile(const ChartDoc& chart, const CompileOptions& options, Diagnostics& diags);

// Load and compile a chart file in one go.
std::shared_ptr<const CompiledChart> compile_file(const std::string& path, const CompileOptions& options,
                                                  Diagnostics& diags);

}  // namespace fbc
