// Reads chart XML into a ChartDoc, with sub-charts, reporting every problem
// at its file:line:column.
#pragma once

#include <functional>
#include <memory>
#include <optional>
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

// Sub-chart files from somewhere other than the disk: the text of the file at a
// path (as the chart names it, made relative to the including file's folder and
// lexically normal), or nullopt for a file that does not exist.
using ChartFiles = std::function<std::optional<std::string>(const std::string& path)>;

// The same, with every sub-chart file read from `files` (the fuzzer: no disk at all).
std::shared_ptr<const ChartDoc> load_chart_text(std::string_view xml, const std::string& path, Diagnostics& diags,
                                                ChartFiles files);

}  // namespace fbc
