// What lint and export take for DCC's rules: the target, its overrides and the BICO wiring (parsed
// and checked by runtime/port/lint_options.hpp).
#pragma once

#include <string>
#include <vector>

#include "runtime/cli/options.hpp"

namespace fbc {

void add_lint_options(Options& cmd, std::string& target, std::string& basic_clock, int& hw_times);

// --bico SIGNAL=PARAM, repeatable.
void add_bico_option(Options& cmd, std::vector<std::string>& bico);

}  // namespace fbc
