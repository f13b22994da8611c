#include "engine/compiler.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "engine/compiler_phases.hpp"
#include "engine/loader.hpp"

namespace fbc {

namespace compile_detail {

std::shared_ptr<const CompiledChart> Compiler::run() {
  out_ = std::make_shared<CompiledChart>();
  out_->name = doc_.name;
  out_->path = doc_.path;
  const int errors_before = diags_.error_count();
  if (!check_clock_and_groups()) return nullptr;
  top_.doc = &doc_;
  // Sized up front from a count of the declarations: regrowing these arrays would touch
  // twice their memory on a large chart. A guess of pins per block that is too high costs
  // only address space.
  std::size_t budget = std::size_t{1} << 22;
  const std::size_t blocks = count_blocks(doc_, budget), pins = blocks * 6;
  flat_.reserve(blocks);
  pin_slot_.reserve(pins);
  pin_owner_.reserve(pins);
  pin_binding_.reserve(pins);
  out_->initial.reserve(pins);
  fixed_.reserve(pins);
  declare_top_inputs();
  declare(top_);
  for (auto& fb : flat_) {
    const std::size_t n = fb.type->pins.size();
    fb.slots = {pin_slot_.data() + fb.pin_begin, n};
    fb.owners = {pin_owner_.data() + fb.pin_begin, n};
    fb.bindings = {pin_binding_.data() + fb.pin_begin, n};
  }
  report_unused_uses();
  for (const auto& [name, text] : opt_.overrides)
    if (!used_overrides_.count(name)) {
      std::vector<std::string_view> names;
      for (const auto& p : out_->params) names.push_back(p.name);
      diags_.error(cli_loc(name), fmt::format("--set {}: the chart has no parameter '{}'; {}", name, name,
                                              hint_or_list(name, names, "parameters")));
    }
  bind(top_);
  bind_top_outputs();
  if (diags_.error_count() > errors_before) return nullptr;
  report_unread_declarations();
  mark_reads();
  if (diags_.error_count() > errors_before) return nullptr;
  build_sequences();
  if (diags_.error_count() > errors_before) return nullptr;
  report_feedback();
  finish();
  infer_units();
  check_experiment();
  if (diags_.error_count() > errors_before) return nullptr;
  return out_;
}

// Blocks in the chart and its sub-charts, once per instance: a guess for sizing, so it
// looks at no more than `budget` declarations (sub-charts used many times over many
// levels multiply).
std::size_t Compiler::count_blocks(const ChartDoc& d, std::size_t& budget) {
  std::size_t n = 0;
  for (const auto& item : d.items) {
    if (budget == 0) break;
    --budget;
    if (std::holds_alternative<BlockDecl>(item))
      ++n;
    else if (const auto& s = std::get<SubchartDecl>(item); s.chart)
      n += count_blocks(*s.chart, budget);
  }
  return n;
}

}  // namespace compile_detail

std::optional<SignalInfo> CompiledChart::find_signal(std::string_view wanted) const {
  const auto it = std::lower_bound(signals.begin(), signals.end(), wanted,
                                   [](const SignalInfo& s, std::string_view n) { return s.name < n; });
  if (it != signals.end() && it->name == wanted) return *it;
  // A connector: the block is everything before the last '.', which a pin name never holds.
  const std::size_t dot = wanted.rfind('.');
  if (dot == std::string_view::npos) return std::nullopt;
  const std::string_view block = wanted.substr(0, dot), pin = wanted.substr(dot + 1);
  const auto b = std::lower_bound(blocks_by_name.begin(), blocks_by_name.end(), block,
                                  [&](std::uint32_t k, std::string_view n) { return blocks[k].name < n; });
  if (b == blocks_by_name.end() || blocks[*b].name != block) return std::nullopt;
  const CompiledBlock& cb = blocks[*b];
  const int k = cb.type->pin_index(pin);
  if (k < 0) return std::nullopt;
  return SignalInfo{std::string(wanted), pin_slot(cb, k), std::string(pin_unit(cb, k))};
}

std::vector<std::string> CompiledChart::signal_names() const {
  std::vector<std::string> names;
  names.reserve(signals.size() + pin_slots.size());
  for (const auto& s : signals) names.push_back(s.name);
  for (const auto& b : blocks)
    for (const auto& p : b.type->pins) names.push_back(b.name + "." + std::string(p.name));
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::optional<std::pair<std::uint32_t, int>> CompiledChart::writer_of(Slot s) const {
  for (std::uint32_t b = 0; b < blocks.size(); ++b) {
    const auto& pins = blocks[b].type->pins;
    for (std::size_t k = 0; k < pins.size(); ++k)
      if (pins[k].dir == PinDir::Out && pin_slot(blocks[b], static_cast<int>(k)) == s)
        return std::pair{b, static_cast<int>(k)};
  }
  return std::nullopt;
}

const ParamInfo* CompiledChart::find_param(std::string_view wanted) const {
  for (const auto& p : params)
    if (p.name == wanted) return &p;
  return nullptr;
}

std::shared_ptr<const CompiledChart> compile(const ChartDoc& chart, const CompileOptions& options, Diagnostics& diags) {
  compile_detail::Compiler c(chart, options, diags);
  auto compiled = c.run();
  if (options.strict && diags.warning_count() > 0) {
    diags.promote_warnings();
    return nullptr;
  }
  return compiled;
}

std::shared_ptr<const CompiledChart> compile_file(const std::string& path, const CompileOptions& options,
                                                  Diagnostics& diags) {
  const auto doc = load_chart_file(path, diags);
  if (!doc) return nullptr;
  return compile(*doc, options, diags);
}

}  // namespace fbc
