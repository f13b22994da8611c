#include "runtime/commands.hpp"

#include <algorithm>
#include <filesystem>
#include <ostream>

#include <fmt/format.h>

#include "engine/compiler.hpp"
#include "engine/context.hpp"
#include "engine/registry.hpp"
#include "engine/text.hpp"
#include "engine/units.hpp"
#include "runtime/block_docs.hpp"
#include "runtime/output.hpp"
#include "runtime/trace.hpp"

namespace fbc {

namespace {

constexpr std::size_t kSequenceListLimit = 200;      // blocks listed per group by `check`
constexpr std::int64_t kMaxTicks = 20'000'000'000;   // a run longer than this is surely a typo

void print_diagnostics(const Diagnostics& d, std::ostream& err) {
  for (const auto& x : d.all()) err << x.str() << '\n';
}

// Loads and compiles; prints every diagnostic. Null when the chart is invalid.
std::shared_ptr<const CompiledChart> build(const ChartArgs& a, std::ostream& err) {
  CompileOptions opt;
  opt.strict = a.strict;
  opt.dataflow = a.dataflow;
  Diagnostics d;
  for (const auto& s : a.set) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      d.error({}, fmt::format("--set '{}': write --set NAME=VALUE, e.g. --set k=60", s));
      continue;
    }
    opt.overrides[s.substr(0, eq)] = s.substr(eq + 1);
  }
  std::shared_ptr<const CompiledChart> c;
  if (!d.has_errors()) c = compile_file(a.chart, opt, d);
  print_diagnostics(d, err);
  if (d.has_errors()) {
    err << fmt::format("{}: {} error(s), {} warning(s)\n", a.chart, d.error_count(), d.warning_count());
    return nullptr;
  }
  return c;
}

std::string group_label(const CompiledGroup& g) { return fmt::format("group {} ({})", g.number, format_duration(g.sampling_ns)); }

}  // namespace

int cmd_check(const ChartArgs& a, std::ostream& out, std::ostream& err) {
  const auto c = build(a, err);
  if (!c) return kExitInvalid;
  out << fmt::format("ok: chart '{}': {} blocks, {} runtime group(s), base clock {}\n", c->name, c->blocks.size(),
                     c->groups.size(), format_duration(c->base_clock_ns));
  for (const auto& g : c->groups) {
    out << fmt::format("  {}: every {} base-clock tick(s), {} block(s), run sequence:\n", group_label(g),
                       g.period_ticks, g.sequence.size());
    for (std::size_t k = 0; k < g.sequence.size() && k < kSequenceListLimit; ++k) {
      const CompiledBlock& b = c->blocks[g.sequence[k]];
      out << fmt::format("    {:>4}  {:<24} {}\n", k + 1, b.name, b.type->name);
    }
    if (g.sequence.size() > kSequenceListLimit)
      out << fmt::format("    ... and {} more\n", g.sequence.size() - kSequenceListLimit);
  }
  if (!c->params.empty()) {
    out << "  parameters:\n";
    for (const auto& p : c->params)
      out << fmt::format("    {} = {}{}{}\n", p.name, format_value(p.value, p.type), p.unit.empty() ? "" : " ",
                         p.unit);
  }
  if (!c->inputs.empty() || !c->outputs.empty()) {
    out << "  interface:\n";
    for (const auto& s : c->inputs) out << fmt::format("    in  {} {}\n", s.name, type_name(s.slot.type));
    for (const auto& s : c->outputs) out << fmt::format("    out {} {}\n", s.name, type_name(s.slot.type));
  }
  return kExitOk;
}

int cmd_run(const RunArgs& a, std::ostream& out, std::ostream& err) {
  std::string why;
  const auto duration = parse_duration_ns(a.duration, &why);
  if (!duration || *duration <= 0) {
    err << fmt::format("error: --duration {}: {}\n", a.duration, duration ? "must be positive" : why);
    return kExitInvalid;
  }
  const auto c = build(a.chart, err);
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
      err << fmt::format("error: --sample {}: {}\n", a.sample,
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
                       hint.empty() ? "signals are named block.PIN, an interface input/output, or a parameter"
                                    : hint);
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

int cmd_blocks(const std::string& type, bool markdown, std::ostream& out, std::ostream& err) {
  if (markdown) {
    out << block_reference_markdown();
    return kExitOk;
  }
  if (type.empty()) {
    out << block_list_text();
    return kExitOk;
  }
  if (const BlockType* t = BlockRegistry::global().find(type)) {
    out << block_text(*t);
    return kExitOk;
  }
  const auto near = BlockRegistry::global().nearest(type);
  std::vector<std::string_view> v(near.begin(), near.end());
  err << fmt::format("error: no block type '{}'{}\n", type, v.empty() ? "" : "; nearest: " + join_quoted(v));
  return kExitInvalid;
}

}  // namespace fbc
