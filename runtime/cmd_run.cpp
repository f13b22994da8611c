// fbchart run: simulate a chart for a simulated time and write a CSV trace.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "engine/context.hpp"
#include "engine/text.hpp"
#include "engine/units.hpp"
#include "runtime/chart_args.hpp"
#include "runtime/command.hpp"
#include "runtime/output.hpp"
#include "runtime/trace.hpp"

namespace fbc {

namespace {

constexpr std::int64_t kMaxTicks = 20'000'000'000;  // a run longer than this is surely a typo

struct RunArgs {
  ChartArgs chart;
  std::string duration = "1s";
  std::vector<std::string> trace;  // signal names; comma lists allowed
  std::string sample;              // empty: the fastest runtime group's sampling time
  std::string out = "out";
  bool force = false;
};

int run(const RunArgs& a, std::ostream& out, std::ostream& err) {
  std::string why;
  const auto duration = parse_duration_ns(a.duration, &why);
  if (!duration || *duration <= 0) {
    err << fmt::format("error: --duration {}: {}\n", a.duration, duration ? "must be positive" : why);
    return kExitInvalid;
  }
  const auto c = build_chart(a.chart, err);
  if (!c) return kExitInvalid;

  const std::int64_t base = c->base_clock_ns;
  if (*duration % base != 0) {
    err << fmt::format("error: --duration {} is not a whole number of base-clock ticks ({})\n", a.duration,
                       format_duration(base));
    return kExitInvalid;
  }
  const std::int64_t ticks = *duration / base;
  if (ticks > kMaxTicks) {
    err << fmt::format("error: --duration {} is {} ticks; more than {} is not supported\n", a.duration, ticks,
                       kMaxTicks);
    return kExitInvalid;
  }
  std::int64_t sample_ticks = c->groups.front().period_ticks;
  if (!a.sample.empty()) {
    const auto s = parse_duration_ns(a.sample, &why);
    if (!s || *s <= 0 || *s % base != 0) {
      err << fmt::format(
          "error: --sample {}: {}\n", a.sample,
          !s ? why : fmt::format("must be a positive multiple of the base clock {}", format_duration(base)));
      return kExitInvalid;
    }
    sample_ticks = *s / base;
  }

  std::vector<std::string> names;
  for (const auto& t : a.trace) {
    std::size_t start = 0;
    while (start <= t.size()) {
      const std::size_t comma = std::min(t.find(',', start), t.size());
      if (comma > start) names.push_back(t.substr(start, comma - start));
      start = comma + 1;
    }
  }
  if (names.empty())
    for (const auto& o : c->outputs) names.push_back(o.name);
  if (names.empty()) {
    err << "error: nothing to trace: the chart has no outputs; name signals with --trace block.PIN,...\n";
    return kExitInvalid;
  }
  std::vector<const SignalInfo*> signals;
  bool bad = false;
  std::vector<std::string_view> all;
  for (const auto& s : c->signals) all.push_back(s.name);
  for (const auto& n : names) {
    if (const SignalInfo* s = c->find_signal(n)) {
      signals.push_back(s);
      continue;
    }
    const std::string hint = did_you_mean(n, all);
    err << fmt::format("error: --trace {}: no such signal in chart '{}'; {}\n", n, c->name,
                       hint.empty() ? "signals are named block.PIN, an interface input/output, or a parameter" : hint);
    bad = true;
  }
  if (bad) return kExitInvalid;

  const std::string csv_name = "trace.csv";
  if (!prepare_output_dir(a.out, {csv_name}, a.force, &why)) {
    err << "error: " << why << '\n';
    return kExitFailure;
  }

  Context ctx(c);
  Trace trace(signals, sample_ticks, static_cast<std::size_t>((ticks + sample_ticks - 1) / sample_ticks));
  for (std::int64_t k = 0; k < ticks; ++k) {
    ctx.step();
    trace.after_step(ctx);
  }
  const std::string path = (std::filesystem::path(a.out) / csv_name).string();
  if (!write_file_atomic(path, trace.csv(base), &why)) {
    err << "error: " << why << '\n';
    return kExitFailure;
  }
  std::string groups;
  for (std::size_t g = 0; g < c->groups.size(); ++g)
    groups += fmt::format("{}{} {}x", g ? ", " : "", group_label(c->groups[g]), ctx.runs(g));
  out << fmt::format("ran '{}' for {}: {} ticks of {}; {}; traced {} signal(s) x {} rows to {}\n", c->name,
                     format_duration(*duration), ticks, format_duration(base), groups, signals.size(), trace.rows(),
                     path);
  return kExitOk;
}

const CommandRegistration reg{
    {"run", "simulate a chart and write a CSV trace", 20, [](CLI::App& cmd) {
       auto a = std::make_shared<RunArgs>();
       add_chart_options(cmd, a->chart);
       cmd.add_option("--duration", a->duration, "simulated time, e.g. 2s or 500ms")->capture_default_str();
       cmd.add_option("--trace", a->trace,
                      "signals to trace: block.PIN, interface or parameter names, "
                      "comma-separated");
       cmd.add_option("--sample", a->sample, "trace sampling time (default: the fastest runtime group's)");
       cmd.add_option("--out", a->out, "output folder")->capture_default_str();
       cmd.add_flag("--force", a->force, "overwrite existing results in the output folder");
       return [a] { return run(*a, std::cout, std::cerr); };
     }}};

}  // namespace
}  // namespace fbc
