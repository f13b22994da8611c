#include "runtime/port/lint_options.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>

#include "engine/text.hpp"
#include "engine/units.hpp"
#include "runtime/io/target.hpp"

namespace fbc {

// The rules the lint and the port sheet assume: the target's (built-in: CU320-2 SERVO, 250 µs,
// 11 hardware times with two kept free), then the command line's.
bool lint_options(const std::string& target, const std::string& basic_clock, int hw_times, port::LintOptions& o,
                  std::ostream& err) {
  std::string why;
  Target t = default_target();
  if (!target.empty()) {
    auto loaded = load_target(target, &why);
    if (!loaded) {
      err << "error: --target: " << why << '\n';
      return false;
    }
    t = *loaded;
  }
  o.basic_clock_ns = t.basic_clock_ns;
  o.min_sampling_ns = t.min_sampling_ns;
  o.software_step_ns = t.software_step_ns;
  o.hw_times = t.sampling_time_budget();
  o.max_hw_sampling_ns = t.max_hardware_sampling_ns;
  o.max_hw_sampling_basis = t.max_hardware_sampling_basis;
  o.max_groups = t.max_runtime_groups;
  o.max_groups_basis = t.max_runtime_groups_basis;
  if (!basic_clock.empty()) {
    const auto bc = parse_duration_ns(basic_clock, &why);
    if (!bc || *bc <= 0) {
      err << fmt::format("error: --basic-clock {}: {}\n", basic_clock, bc ? "must be positive" : why);
      return false;
    }
    o.basic_clock_ns = *bc;
  }
  if (hw_times >= 0) o.hw_times = hw_times;
  return true;
}

bool parse_bico(const std::vector<std::string>& args, std::map<std::string, std::string>& out, std::ostream& err) {
  for (const auto& b : args) {
    const auto eq = b.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == b.size()) {
      err << fmt::format("error: --bico '{}': write --bico SIGNAL=PARAMETER, e.g. --bico omega_r=r0063\n", b);
      return false;
    }
    out[b.substr(0, eq)] = b.substr(eq + 1);
  }
  return true;
}

bool bico_signals_known(const CompiledChart& c, const std::map<std::string, std::string>& bico, std::ostream& err) {
  for (const auto& [name, param] : bico) {
    const bool output = std::any_of(c.outputs.begin(), c.outputs.end(), [&](auto& s) { return s.name == name; });
    if (!output && std::none_of(c.inputs.begin(), c.inputs.end(), [&](auto& s) { return s.name == name; })) {
      err << fmt::format("error: --bico {}={}: chart '{}' has no interface input or output '{}'\n", name, param,
                         c.name, name);
      return false;
    }
    // As bico= in the chart: an input reads an r or p parameter, an output feeds a p parameter.
    if (!is_drive_parameter(param, output ? "p" : "rp")) {
      err << fmt::format("error: --bico {}={}: {}; write {}, e.g. --bico {}={}\n", name, param,
                         output ? fmt::format("output '{}' feeds a BICO sink, which is a p parameter", name)
                                : fmt::format("'{}' is not a drive parameter", param),
                         output ? "p<number>[index]" : "r<number> or p<number>, [index] optional", name,
                         output ? "p1503" : "r0063");
      return false;
    }
  }
  return true;
}

}  // namespace fbc
