#include "runtime/fmi/fmu_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "engine/loader.hpp"

#include "runtime/io/sha256.hpp"

namespace fbc::fmi {

namespace {

std::optional<FmiType> fmi_type(DataType t) {
  switch (t) {
    case DataType::REAL:
    case DataType::LREAL: return FmiType::Real;
    case DataType::BOOL: return FmiType::Boolean;
    case DataType::UDINT: return std::nullopt;  // beyond fmi2Integer (int32)
    default: return FmiType::Integer;
  }
}

}  // namespace

std::vector<FmuVariable> fmu_variables(const Context& ctx, const std::vector<std::string>& locals,
                                       std::vector<std::string>* skipped) {
  const CompiledChart& c = ctx.chart();
  std::vector<FmuVariable> out;
  const auto add = [&](const std::string& name, Slot slot, const std::string& unit, const char* causality,
                       const char* variability, std::string description, int param) {
    const auto t = fmi_type(slot.type);
    if (!t) {
      if (skipped) skipped->push_back(fmt::format("{} ({}): FMI 2.0 has no type for all of its values", name, type_name(slot.type)));
      return;
    }
    FmuVariable v{name, static_cast<unsigned>(out.size() + 1), causality, variability, *t, slot, unit, ctx.read(slot),
                  std::move(description), param};
    out.push_back(std::move(v));
  };
  for (const SignalInfo& s : c.inputs) add(s.name, s.slot, s.unit, "input", "discrete", "interface input", -1);
  for (const SignalInfo& s : c.outputs) add(s.name, s.slot, s.unit, "output", "discrete", "interface output", -1);
  for (std::size_t k = 0; k < c.params.size(); ++k) {
    const ParamInfo& p = c.params[k];
    if (p.structural || !p.unread.empty()) {
      if (skipped)
        skipped->push_back(fmt::format("parameter {}: {}", p.name,
                                       p.structural ? "sets a sampling time, which a running chart cannot change"
                                                    : p.unread));
      continue;
    }
    add(p.name, p.slot, p.unit, "parameter", "tunable", p.doc, static_cast<int>(k));
  }
  for (const std::string& n : locals)
    if (const auto s = c.find_signal(n)) add(n, s->slot, s->unit, "local", "discrete", "traced signal", -1);
  return out;
}

void chart_files_of(const ChartDoc& doc, std::vector<std::string>& out) {
  if (std::find(out.begin(), out.end(), doc.path) != out.end()) return;
  out.push_back(doc.path);
  for (const auto& item : doc.items)
    if (const auto* sc = std::get_if<SubchartDecl>(&item)) {
      if (sc->chart) chart_files_of(*sc->chart, out);
      for (const SubchartUse& u : sc->uses)
        if (u.chart) chart_files_of(*u.chart, out);
    }
  if (doc.experiment && !doc.experiment->real.empty()) {
    const auto real = std::filesystem::path(doc.path).parent_path() / doc.experiment->real;
    Diagnostics ignored;  // it loaded when the chart was compiled
    if (const auto r = load_chart_file(real.string(), ignored)) chart_files_of(*r, out);
  }
}

std::string fmu_guid(const std::vector<std::pair<std::string, std::string>>& files) {
  Sha256 h;
  h.update(fmt::format("fbchart {} fmu\n", FBCHART_VERSION));
  for (const auto& [name, text] : files) {
    h.update(fmt::format("{}\n{}\n", name, text.size()));
    h.update(text);
  }
  const std::string x = h.hex();
  return fmt::format("{{{}-{}-{}-{}-{}}}", x.substr(0, 8), x.substr(8, 4), x.substr(12, 4), x.substr(16, 4),
                     x.substr(20, 12));
}

}  // namespace fbc::fmi
