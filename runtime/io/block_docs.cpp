#include "runtime/io/block_docs.hpp"

#include <cctype>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "engine/registry.hpp"
#include "runtime/io/format.hpp"

namespace fbc {

namespace {

std::string format_default(const PinSpec& p) {
  const double fmax = std::numeric_limits<float>::max();
  if (p.type == DataType::REAL && std::abs(p.init) == fmax) return p.init > 0 ? "3.40282e+38" : "-3.40282e+38";
  return format_value(p.init, p.type);
}

std::string format_range(const PinSpec& p) {
  if (std::isinf(p.min) && std::isinf(p.max)) return "";
  auto bound = [&](double v) {
    if (std::isinf(v)) return std::string(v < 0 ? "-inf" : "inf");
    if (std::abs(v) >= std::numeric_limits<float>::max()) return std::string(v < 0 ? "-3.40282e+38" : "3.40282e+38");
    return fmt::format("{}", v);
  };
  return bound(p.min) + " ... " + bound(p.max);
}

// "y (REAL)", "buf (REAL x 129)": the real-valued state linearize perturbs.
std::string state_list(const BlockType& t) {
  std::string s;
  for (const StateVar& v : t.states) {
    if (!s.empty()) s += ", ";
    s += fmt::format("{} ({}{})", v.name, type_name(v.type), v.count > 1 ? fmt::format(" x {}", v.count) : "");
  }
  return s;
}

// Whether a public text confirms the block, in one word for tables.
std::string_view source_word(const BlockType& t) {
  return !t.dcc_standard ? "simulation" : t.confirmed_by.empty() ? "assumed" : "confirmed";
}

// The block's source, in a sentence.
std::string source_text(const BlockType& t) {
  if (!t.dcc_standard) return "not a DCC block: a model for simulation.";
  if (t.confirmed_by.empty() && !t.assumed_basis.empty())
    return fmt::format("assumed: no public text was found for this type; {}. Check it against the DCC block manual "
                       "and the drive's DCB library before relying on a ported chart.",
                       t.assumed_basis);
  if (t.confirmed_by.empty())
    return "assumed: no public text was found for its connectors or its algorithm; they follow the block's name, "
           "DCC's naming rules and its rule that no REAL result is NaN or INF. Check them against the DCC block "
           "manual before relying on a ported chart.";
  return fmt::format("confirmed by {}.", t.confirmed_by);
}

// The connector's type as DCC names it: a time connector is DCC's time type TS, a REAL in ms.
std::string dcc_type(const PinSpec& p) { return p.time ? "TS (REAL, ms)" : std::string(type_name(p.type)); }

// GitHub's heading anchors: lower case.
std::string anchor(std::string_view name) {
  std::string a(name);
  for (char& c : a) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return a;
}

}  // namespace

std::string block_list_text() {
  std::string out;
  for (const BlockType* t : BlockRegistry::global().all())
    out += fmt::format("{:<14} {:<14} {:<10} {}{}\n", t->name, t->family, source_word(*t), t->summary,
                       t->dcc_standard ? "" : " [simulation only]");
  return out;
}

// A connector's unit, or where an output's comes from (PinSpec::unit_flow).
std::string unit_text(const PinSpec& p) {
  if (!p.unit.empty() || p.unit_flow == UnitFlow::None) return std::string(p.unit);
  std::string from;
  for_each_name(p.unit_from, [&](std::string_view n) { from += (from.empty() ? "" : ", ") + std::string(n); });
  switch (p.unit_flow) {
    case UnitFlow::Same: return fmt::format("as {}", from);
    case UnitFlow::Integral: return fmt::format("{}'s·s at {} = 1 s, else {}'s", from, p.unit_time, from);
    case UnitFlow::Derivative: return fmt::format("{}'s/s at {} = 1 s, else {}'s", from, p.unit_time, from);
    case UnitFlow::None: break;
  }
  return {};
}

std::string block_text(const BlockType& t) {
  std::string out = fmt::format("{} — {}\nfamily: {}{}\n\n", t.name, t.summary, t.family,
                                t.dcc_standard ? "" : " (simulation only, not a DCC block)");
  out += "connectors:\n";
  for (const auto& p : t.pins) {
    const std::string range = format_range(p);
    out += fmt::format("  {:<3} {:<8} {:<6} {:<14} {:<10} {}{}{}\n", p.dir == PinDir::In ? "in" : "out", p.name,
                       p.time ? "TS" : type_name(p.type), p.required ? "(required)" : format_default(p), unit_text(p), p.doc,
                       range.empty() ? "" : " [" + range + "]", "");
  }
  out += fmt::format("\nalgorithm:\n  {}\n", t.algorithm);
  out += fmt::format("\nsource: {}\n", source_text(t));
  if (!t.states.empty()) out += fmt::format("\nreal-valued state (fbchart linearize perturbs it):\n  {}\n", state_list(t));
  out += t.native.empty()
             ? std::string("\nnative code (--native): called through its step, as the interpreter calls it\n")
             : fmt::format("\nnative code (--native): inlined, from {}\n", t.native.front().header);
  return out;
}

std::string block_reference_markdown() {
  std::string out =
      "# Block reference\n\n"
      "Generated from the block registry by `fbchart blocks --markdown`; a test fails when this file is stale.\n"
      "A time connector is of DCC's time type TS: a REAL in ms, as DCC's PT1.T is (docs/dcc.md, \"Time "
      "connectors\"); a value on it is written with its unit (10ms, 0.01s). TA is the sampling time of the block's "
      "runtime group. REAL is a 32-bit float, as on the converter. The *type* column is the connector's DCC data "
      "type. An output whose *unit* says \"as X\" takes the unit of what its inputs read (a sum of two speeds in "
      "rad/s is in rad/s): fbchart infers it for traces and plots and warns where the inputs disagree "
      "(docs/chart-format.md, \"Units\").\n\n"
      "The column *source* says how sure each block is: *confirmed* where a public Siemens text gives its "
      "connectors and algorithm (named in its section, with what it leaves open), *assumed* where none was found "
      "(the port sheet lists the assumed blocks a chart uses), *simulation* for the drive and plant models.\n\n";
  std::map<std::string_view, std::vector<const BlockType*>> by_family;
  for (const BlockType* t : BlockRegistry::global().all()) by_family[t->family].push_back(t);
  out += "| type | family | summary | source |\n|---|---|---|---|\n";
  for (const BlockType* t : BlockRegistry::global().all())
    out += fmt::format("| [{}](#{}) | {} | {}{} | {} |\n", t->name, anchor(t->name), t->family, t->summary,
                       t->dcc_standard ? "" : " (simulation only)", source_word(*t));
  for (const auto& [family, types] : by_family) {
    out += fmt::format("\n## {}\n", family);
    for (const BlockType* t : types) {
      out += fmt::format("\n### {}\n\n{}{}\n\n", t->name, t->summary,
                         t->dcc_standard ? "" : " *Simulation only: not a DCC standard block.*");
      out += "| dir | connector | type | default | unit | meaning |\n|---|---|---|---|---|---|\n";
      for (const auto& p : t->pins) {
        const std::string range = format_range(p);
        out += fmt::format("| {} | {} | {} | {} | {} | {}{} |\n", p.dir == PinDir::In ? "in" : "out", p.name,
                           dcc_type(p), p.required ? "required" : format_default(p), unit_text(p), p.doc,
                           range.empty() ? "" : " (range " + range + ")");
      }
      out += fmt::format("\nAlgorithm: {}\n", t->algorithm);
      out += fmt::format("\nSource: {}\n", source_text(*t));
      if (!t->states.empty()) out += fmt::format("\nReal-valued state (perturbed by `fbchart linearize`): {}\n", state_list(*t));
      out += t->native.empty()
                 ? std::string("\nNative code (`--native`): called through its step, as the interpreter calls it.\n")
                 : fmt::format("\nNative code (`--native`): inlined, from `{}`.\n", t->native.front().header);
    }
  }
  return out;
}

}  // namespace fbc
