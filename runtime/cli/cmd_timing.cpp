// fbchart timing: the computing time and load of each runtime group on a
// target control unit (estimated from the target's table), and with --host the
// same measured on this machine.
#include <fmt/format.h>

#include <iostream>

#include "runtime/cli/chart_args.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/sim/host_timing.hpp"
#include "runtime/io/target.hpp"
#include "runtime/sim/timing.hpp"

namespace fbc {

namespace {

struct TimingArgs {
  ChartArgs chart;
  std::string target;  // empty: the built-in default
  bool check = false;
  bool host = false;
  std::int64_t host_ticks = 0;
  int host_repeats = 5;
};

int timing(const TimingArgs& a, std::ostream& out, std::ostream& err) {
  Target target = default_target();
  if (!a.target.empty()) {
    std::string why;
    auto t = load_target(a.target, &why);
    if (!t) {
      err << "error: --target: " << why << '\n';
      return kExitInvalid;
    }
    target = std::move(*t);
  }
  const auto c = build_chart(a.chart, err);
  if (!c) return kExitInvalid;
  const TimingReport r = analyse_timing(*c, target);
  out << format_timing(*c, target, r);
  if (a.host) {
    HostOptions o;
    o.ticks = a.host_ticks;
    o.repeats = a.host_repeats;
    out << format_host(*c, measure_host(c, o));
  }
  return a.check && !r.flags.empty() ? kExitFailure : kExitOk;
}

const CommandRegistration reg{
    {"timing", "computing time and load per runtime group on a target control unit (estimate), or on this host",
     40, [](Options& cmd) {
       auto a = std::make_shared<TimingArgs>();
       add_chart_options(cmd, a->chart);
       cmd.add_option("--target", a->target,
                      "target file (charts/targets/*.target); default: the built-in CU320-2 rule of thumb");
       cmd.add_flag("--check", a->check, "exit 1 when anything is flagged (overload, budget, sampling times)");
       cmd.add_flag("--host", a->host, "also measure each group and block type on this machine");
       cmd.add_option("--host-ticks", a->host_ticks, "base-clock ticks per host run (default: 1 s simulated)");
       cmd.add_option("--host-repeats", a->host_repeats, "host runs; the best counts").capture_default_str();
       return [a] { return timing(*a, std::cout, std::cerr); };
     }}};

}  // namespace
}  // namespace fbc
