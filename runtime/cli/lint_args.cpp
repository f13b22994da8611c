#include "runtime/cli/lint_args.hpp"

namespace fbc {

void add_lint_options(Options& cmd, std::string& target, std::string& basic_clock, int& hw_times) {
  cmd.add_option("--target", target,
                 "target file with the basic clock and sampling-time budget "
                 "(default: built-in CU320-2, SERVO)");
  cmd.add_option("--basic-clock", basic_clock,
                 "basic clock for hardware sampling times (default: the target's, 250us)");
  cmd.add_option("--hw-times", hw_times,
                 "distinct hardware sampling times the charts may use (default: the target's, 11 - 2 kept free)");
}

void add_bico_option(Options& cmd, std::vector<std::string>& bico) {
  cmd.add_option("--bico", bico,
                 "wire an interface signal to a drive parameter: SIGNAL=PARAMETER, e.g. omega_r=r0063 "
                 "(adds to or replaces the chart's bico=)");
}

}  // namespace fbc
