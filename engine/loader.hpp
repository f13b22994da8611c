// Reads chart XML into a ChartDoc, with sub-charts, reporting every problem
// at its file:line:column.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "engine/diagnostics.hpp"
#include "engine/model.hpp"

namespace fbc {

// Returns the chart, or null when it has errors (all of them are in diags).
std::shared_ptr<const ChartDoc> load_chart_file(const std::string& path, Diagnostics& diags);

// The same from text in memory; `path` names it in diagnostics and anchors
// relative sub-chart file names.
std::shared_ptr<const ChartDoc> load_chart_text(std::string_view xml, const std::string& path, Diagnostics& diags);

}  // namespace fbc
