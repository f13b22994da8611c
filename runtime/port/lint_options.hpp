// The sampling-time rules lint and the port sheet assume, from a target file and the command line.
#pragma once

#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "runtime/port/lint.hpp"

namespace fbc {

bool lint_options(const std::string& target, const std::string& basic_clock, int hw_times, port::LintOptions& o,
                  std::ostream& err);

// --bico SIGNAL=PARAM (repeatable), as lint and export take it: parsed into `out`, then checked
// against the chart's interface.
bool parse_bico(const std::vector<std::string>& args, std::map<std::string, std::string>& out, std::ostream& err);
bool bico_signals_known(const CompiledChart& c, const std::map<std::string, std::string>& bico, std::ostream& err);

}  // namespace fbc
