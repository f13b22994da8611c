#include "runtime/cli/chart_args.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <map>
#include <optional>
#include <ostream>

#include "engine/compiler.hpp"
#include "engine/text.hpp"
#include "engine/units.hpp"
#include "runtime/io/input_file.hpp"

namespace fbc {

void add_chart_options(Options& cmd, ChartArgs& a) {
  cmd.add_option("chart", a.chart, "chart XML file").required();
  cmd.add_option("--set", a.set, "override a parameter: NAME=VALUE (units allowed: 21ms, 1200rpm)");
  cmd.add_option("--set-file", a.set_files,
                 "override parameters from a file: a NAME = VALUE line each (units allowed), # comments; --set wins");
  cmd.add_flag("--strict", a.strict, "treat warnings (feedback loops) as errors");
  cmd.add_flag("--dataflow", a.dataflow, "order every runtime group by data flow instead of the chart's order");
}

namespace {

constexpr std::uintmax_t kMaxSetFileBytes = 1 << 20;  // a parameter file is a page or two

}  // namespace

std::vector<std::string> all_overrides(const ChartArgs& a, Diagnostics& d) {
  std::vector<std::string> out;
  for (const auto& file : a.set_files) {
    std::string why;
    const auto text = read_input_file(file, kMaxSetFileBytes, "parameter file", &why);
    if (!text) {
      d.error({intern_file_name(file), 0, 0}, fmt::format("--set-file: {}", why));
      continue;
    }
    std::map<std::string, int> first;  // name -> line
    std::size_t at = 0;
    for (int line = 1; at <= text->size(); ++line) {
      const std::size_t end = std::min(text->find('\n', at), text->size());
      std::string_view l(text->data() + at, end - at);
      at = end + 1;
      if (!l.empty() && l.back() == '\r') l.remove_suffix(1);
      if (const auto hash = l.find('#'); hash != std::string_view::npos) l = l.substr(0, hash);
      const std::size_t lead = l.find_first_not_of(" \t");
      if (lead == std::string_view::npos) continue;
      const auto eq = l.find('=');
      const auto trim = [](std::string_view v) {
        while (!v.empty() && (v.front() == ' ' || v.front() == '\t')) v.remove_prefix(1);
        while (!v.empty() && (v.back() == ' ' || v.back() == '\t')) v.remove_suffix(1);
        return std::string(v);
      };
      const std::string name = eq == std::string_view::npos ? "" : trim(l.substr(0, eq));
      const std::string value = eq == std::string_view::npos ? "" : trim(l.substr(eq + 1));
      if (name.empty() || value.empty()) {
        d.error({intern_file_name(file), line, static_cast<int>(lead) + 1},
                "--set-file: write one NAME = VALUE a line (units allowed: Tn = 21ms), # starts a comment");
        continue;
      }
      if (const auto [it, fresh] = first.emplace(name, line); !fresh) {
        d.error({intern_file_name(file), line, static_cast<int>(lead) + 1},
                fmt::format("--set-file: '{}' is set twice in the file (first at line {})", name, it->second));
        continue;
      }
      out.push_back(name + "=" + value);
    }
  }
  out.insert(out.end(), a.set.begin(), a.set.end());
  return out;
}

std::shared_ptr<const CompiledChart> build_chart(const ChartArgs& a, std::ostream& err) {
  CompileOptions opt;
  opt.strict = a.strict;
  opt.dataflow = a.dataflow;
  Diagnostics d;
  for (const auto& s : all_overrides(a, d)) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      d.error({}, fmt::format("--set '{}': write --set NAME=VALUE, e.g. --set k=60", s));
      continue;
    }
    opt.overrides[s.substr(0, eq)] = s.substr(eq + 1);
  }
  std::shared_ptr<const CompiledChart> c;
  if (!d.has_errors()) c = compile_file(a.chart, opt, d);
  for (const auto& x : d.all()) err << x.str() << '\n';
  if (d.dropped() > 0)
    err << fmt::format("note: {} more error(s) and warning(s) not shown\n", d.dropped());
  if (d.has_errors()) {
    err << fmt::format("{}: {} error(s), {} warning(s)\n", a.chart, d.error_count(), d.warning_count());
    return nullptr;
  }
  return c;
}

std::shared_ptr<const CompiledChart> build_real_chart(const ChartArgs& a, const CompiledChart& emulated,
                                                      std::ostream& err, bool* ok) {
  *ok = true;
  if (!emulated.experiment || emulated.experiment->real.empty()) return nullptr;
  const ExperimentSpec& x = *emulated.experiment;
  ChartArgs real_args = a;
  real_args.chart = (std::filesystem::path(a.chart).parent_path() / x.real).lexically_normal().string();
  // The overrides name the emulated chart's parameters. One the real chart has too (the DUT's, say)
  // is set there as well, so the load error compares like with like; the others are said.
  real_args.set.clear();
  real_args.set_files.clear();
  auto real = build_chart(real_args, err);
  if (!real) err << Diagnostic{Severity::Note, x.real_loc, "in the real-load chart named here"}.str() << '\n';
  Diagnostics said;  // the emulated chart's build has reported them
  const std::vector<std::string> sets = all_overrides(a, said);
  if (real && !sets.empty()) {
    for (const auto& s : sets) {
      const std::string name = s.substr(0, s.find('='));
      if (real->find_param(name))
        real_args.set.push_back(s);
      else
        err << fmt::format("note: --set {}: the real-load chart {} has no parameter '{}', so its run (the load "
                           "error's and twin's reference) keeps its own\n",
                           s, real_args.chart, name);
    }
    if (!real_args.set.empty()) real = build_chart(real_args, err);
  }
  if (real)
    for (const std::string* role : {&x.speed_actual, &x.torque_dut})
      if (!real->find_signal(*role)) {
        err << fmt::format("error: {}: no signal '{}'; the real chart names its signals as the experiment's roles\n",
                           real_args.chart, *role);
        real = nullptr;
      }
  *ok = real != nullptr;
  return real;
}

}  // namespace fbc
