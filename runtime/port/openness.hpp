// C# for TIA Portal Openness that recreates a chart with the calls dcc-facts.md names.
#pragma once

#include <string>

#include "runtime/port/lint.hpp"
#include "runtime/port/port_model.hpp"

namespace fbc::port {

std::string openness_csharp(const PortChart& c, const std::string& source, const LintOptions& lint);

}  // namespace fbc::port
