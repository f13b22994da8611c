// The sampling-time rules lint and the port sheet assume, from a target file and the command line.
#pragma once

#include <iosfwd>
#include <string>

#include "runtime/port/lint.hpp"

namespace CLI {
class App;
}

namespace fbc {

void add_lint_options(CLI::App& cmd, std::string& target, std::string& basic_clock, int& hw_times);
bool lint_options(const std::string& target, const std::string& basic_clock, int hw_times, port::LintOptions& o,
                  std::ostream& err);

}  // namespace fbc
