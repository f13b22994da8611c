// Compiler phase: every input pin bound to its source (a literal, a parameter, an
// input, another block's output), with its type, unit and range checked.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <span>

#include "engine/compiler_phases.hpp"
#include "engine/loader.hpp"
#include "engine/name_index.hpp"
#include "engine/registry.hpp"
#include "engine/text.hpp"
#include "engine/units.hpp"

namespace fbc::compile_detail {

void Compiler::bind(Scope& sc) {
  for (const auto& item : sc.order) {
    if (std::holds_alternative<int>(item))
      bind_block(flat_[static_cast<std::size_t>(std::get<int>(item))]);
    else
      bind(*std::get<Scope*>(item));
  }
  if (sc.inst) {
    // Every wired input must exist; every output must resolve (even if nothing reads it).
    std::vector<std::string_view> names;
    for (const auto& in : sc.doc->inputs) names.push_back(in.name);
    for (const auto& pb : sc.inst->inputs)
      if (!std::any_of(sc.doc->inputs.begin(), sc.doc->inputs.end(), [&](auto& in) { return in.name == pb.pin; }))
        diags_.error(pb.loc, fmt::format("<pin> {}.{}: sub-chart '{}' has no input '{}'; {}", sc.inst->name, pb.pin,
                                         sc.inst->name, pb.pin, hint_or_list(pb.pin, names, "inputs")));
    for (const auto& in : sc.doc->inputs) resolve_input(sc, in.name);
    for (const auto& o : sc.doc->outputs)
      if (auto src = resolve_output(sc, o.name)) out_->signals.push_back({sc.prefix + o.name, src->slot, o.unit});
  }
}

void Compiler::bind_block(FlatBlock& fb) {
  const BlockDecl& b = *fb.decl;
  const BlockType& t = *fb.type;
  for (const auto& pb : b.pins) {
    const int k = t.pin_index(pb.pin);
    if (k < 0) {
      std::vector<std::string_view> pin_names;
      for (const auto& p : t.pins) pin_names.push_back(p.name);
      diags_.error(pb.loc, fmt::format("<pin> {}.{}: {} has no connector '{}'; {}", b.name, pb.pin, t.name, pb.pin,
                                       hint_or_list(pb.pin, pin_names, "connectors")));
      continue;
    }
    if (t.pins[static_cast<std::size_t>(k)].dir == PinDir::Out) {
      diags_.error(pb.loc, fmt::format("<pin> {}.{}: '{}' is an output of {}; outputs are read with "
                                       "from=\"{}.{}\" on the input they feed",
                                       b.name, pb.pin, pb.pin, t.name, b.name, pb.pin));
      continue;
    }
    fb.bindings[static_cast<std::size_t>(k)] = &pb;
  }
  for (std::size_t k = 0; k < t.pins.size(); ++k) {
    const PinSpec& p = t.pins[k];
    if (p.dir != PinDir::In) continue;
    const auto what = [&] { return fmt::format("{}.{} ({} {})", b.name, p.name, t.name, type_name(p.type)); };
    std::optional<Source> src;
    if (const PinBinding* pb = fb.bindings[k]) {
      if (p.time && !time_literal_has_unit(p, *pb, what)) continue;
      // A literal with a unit on an input an output's unit follows (PROFILE's Y1 = 1500rpm, ADD's
      // X2 = 0.5rad/s): taken in SI, and its unit flows on (compile_units.cpp).
      std::string_view unit = p.unit;
      if (unit.empty() && pb->source.kind == PinSource::Kind::Value && t.unit_follows(p.name)) {
        std::string why;
        if (const auto q = parse_quantity(pb->source.text, &why); q && !q->unit.empty()) unit = si_unit(q->unit);
      }
      src = resolve(*fb.scope, pb->source, p.type, unit, what);
      if (src && !unit.empty() && p.unit.empty()) literal_units_.emplace_back(src->slot, std::string(unit));
      if (src && p.time && src->unit.empty() &&
          (pb->source.kind == PinSource::Kind::Param || pb->source.kind == PinSource::Kind::Input)) {
        diags_.error(pb->source.loc, fmt::format("{}: '{}' has no unit; {} is a time connector, which DCC reads in "
                                                 "ms: declare it with unit=\"ms\"",
                                                 what(), pb->source.text, p.name));
        continue;
      }
      if (src && src->value) check_range(p, *src->value, pb->source, what);
    } else if (p.required) {
      diags_.error(b.loc, fmt::format("<block> '{}': required input {} is not connected; add <pin name=\"{}\" "
                                      "from=\"...\"/> or value=\"...\"",
                                      b.name, what(), p.name));
    } else {
      src = Source{constant(p.type, p.init), -1, std::string(p.unit), "default", p.init};
    }
    if (!src) continue;
    fb.slots[k] = src->slot.index;
    fb.owners[k] = src->owner;
  }
}

// A value on a DCC time connector carries its unit: DCC reads a bare number in ms, a chart
// written for seconds would be off by 1000 without a word.
bool Compiler::time_literal_has_unit(const PinSpec& p, const PinBinding& pb, const Subject& what) {
  if (pb.source.kind != PinSource::Kind::Value) return true;
  std::string why;
  const auto q = parse_quantity(pb.source.text, &why);
  if (!q || !q->unit.empty() || q->value == 0) return true;  // malformed: resolve says so; 0 is 0 in any unit
  const std::string n = fmt::format("{}", q->value);
  diags_.error(pb.source.loc,
               fmt::format("{}: '{}' has no unit; {} is a time connector, which DCC reads in ms: write "
                           "value=\"{}ms\" for {} ms, or the time in another unit (value=\"{}s\" for {} s)",
                           what, n, p.name, n, n, n, n));
  return false;
}

// A constant or parameter on an input must lie in the range the block declares.
void Compiler::check_range(const PinSpec& p, double v, const PinSource& ps, const Subject& what) {
  if (v >= p.min && v <= p.max) return;
  diags_.error(ps.loc, fmt::format("{}: value {} is outside the accepted range {} ... {}{}", what, v, p.min, p.max,
                                   p.unit.empty() ? "" : fmt::format(" {}", p.unit)));
}

bool Compiler::check_type(const Source& src, DataType want, std::string_view want_unit, const PinSource& ps,
                          const Subject& what) {
  if (src.slot.type != want) {
    const BlockType* conv = BlockRegistry::global().converter(src.slot.type, want);
    diags_.error(ps.loc, fmt::format("{}: type mismatch: '{}' is {}, the input is {}; no implicit conversion, {}",
                                     what, src.name, type_name(src.slot.type), type_name(want),
                                     conv ? fmt::format("insert a conversion block {} (X {}, Y {})", conv->name,
                                                        type_name(src.slot.type), type_name(want))
                                          : fmt::format("and no block converts {} to {}", type_name(src.slot.type),
                                                        type_name(want))));
    return false;
  }
  if (!src.unit.empty() && !want_unit.empty() && src.unit != want_unit) {
    std::string why;
    const auto factor = convert_to(Quantity{1.0, src.unit}, want_unit, &why);
    diags_.error(ps.loc, fmt::format("{}: unit mismatch: '{}' is in {}, the input takes {}; convert it first{}", what,
                                     src.name, src.unit, want_unit,
                                     factor ? fmt::format(" (1 {} = {} {})", src.unit, *factor, want_unit) : ""));
    return false;
  }
  return true;
}

std::optional<Source> Compiler::resolve_param(Scope& sc, const PinSource& ps, DataType want, std::string_view unit,
                                              const Subject& what) {
  auto it = sc.params.find(ps.text);
  if (it == sc.params.end()) {
    std::vector<std::string_view> names;
    for (const auto& p : sc.doc->params) names.push_back(p.name);
    diags_.error(ps.loc, fmt::format("{}: unknown parameter '{}'; {}", what, ps.text,
                                     hint_or_list(ps.text, names, "parameters")));
    return std::nullopt;
  }
  if (it->second < 0) return std::nullopt;
  const ParamInfo& p = out_->params[static_cast<std::size_t>(it->second)];
  Source src{p.slot, -1, p.unit, "parameter " + ps.text, p.value};
  if (!check_type(src, want, unit, ps, what)) return std::nullopt;
  return src;
}

std::optional<Source> Compiler::resolve(Scope& sc, const PinSource& ps, DataType want, std::string_view unit,
                                        const Subject& what) {
  switch (ps.kind) {
    case PinSource::Kind::Value: {
      std::string why;
      const auto v = parse_literal(ps.text, want, unit, &why);
      if (!v) {
        diags_.error(ps.loc, fmt::format("{}: {}", what, why));
        return std::nullopt;
      }
      return Source{constant(want, *v), -1, std::string(unit), ps.text, *v};
    }
    case PinSource::Kind::Param:
      return resolve_param(sc, ps, want, unit, what);
    case PinSource::Kind::Input: {
      const auto decl =
          std::find_if(sc.doc->inputs.begin(), sc.doc->inputs.end(), [&](auto& in) { return in.name == ps.text; });
      if (decl == sc.doc->inputs.end()) {
        std::vector<std::string_view> names;
        for (const auto& in : sc.doc->inputs) names.push_back(in.name);
        diags_.error(ps.loc, fmt::format("{}: the chart has no input '{}'; {}", what, ps.text,
                                         hint_or_list(ps.text, names, "inputs")));
        return std::nullopt;
      }
      auto src = resolve_input(sc, ps.text);
      if (!src || !check_type(*src, want, unit, ps, what)) return std::nullopt;
      return src;
    }
    case PinSource::Kind::From: {
      auto src = resolve_from(sc, ps, what);
      if (!src || !check_type(*src, want, unit, ps, what)) return std::nullopt;
      return src;
    }
  }
  return std::nullopt;
}

std::optional<Source> Compiler::resolve_from(Scope& sc, const PinSource& ps, const Subject& what) {
  const auto dot = ps.text.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == ps.text.size()) {
    diags_.error(ps.loc, fmt::format("{}: from=\"{}\" names no output; write from=\"block.PIN\", e.g. "
                                     "from=\"int1.Y\"",
                                     what, ps.text));
    return std::nullopt;
  }
  const std::string head = ps.text.substr(0, dot), rest = ps.text.substr(dot + 1);
  if (const int* b = sc.blocks.find(head)) {
    const FlatBlock& fb = flat_[static_cast<std::size_t>(*b)];
    const int k = fb.type->pin_index(rest);
    if (k < 0 || fb.type->pins[static_cast<std::size_t>(k)].dir != PinDir::Out) {
      std::vector<std::string_view> outs;
      for (const auto& p : fb.type->pins)
        if (p.dir == PinDir::Out) outs.push_back(p.name);
      diags_.error(ps.loc, fmt::format("{}: {} '{}' has no output '{}'; {}", what, fb.type->name, head, rest,
                                       hint_or_list(rest, outs, "outputs")));
      return std::nullopt;
    }
    const PinSpec& p = fb.type->pins[static_cast<std::size_t>(k)];
    return Source{{p.type, fb.slots[static_cast<std::size_t>(k)]}, *b, std::string(p.unit), ps.text, std::nullopt};
  }
  if (auto s = sc.subs.find(head); s != sc.subs.end()) {
    Scope& sub = *s->second;
    if (!std::any_of(sub.doc->outputs.begin(), sub.doc->outputs.end(), [&](auto& o) { return o.name == rest; })) {
      std::vector<std::string_view> outs;
      for (const auto& o : sub.doc->outputs) outs.push_back(o.name);
      diags_.error(ps.loc, fmt::format("{}: sub-chart '{}' has no output '{}'; {}", what, head, rest,
                                       hint_or_list(rest, outs, "outputs")));
      return std::nullopt;
    }
    auto src = resolve_output(sub, rest);
    if (src) src->name = ps.text;
    return src;
  }
  if (sc.placeholders.contains(head)) return std::nullopt;  // reported at the placeholder
  std::vector<std::string_view> names;
  if (!diags_.full()) {            // else the hint is not shown: spare the list of every block
    if (sc.block_names.empty()) {  // sorted once per scope: a chart may name a hundred wrong blocks
      sc.block_names = sc.blocks.names();
      std::sort(sc.block_names.begin(), sc.block_names.end());
    }
    names = sc.block_names;
    for (const auto& [n, i] : sc.subs) names.push_back(n);
  }
  diags_.error(ps.loc, fmt::format("{}: from=\"{}\": no block or sub-chart '{}' in chart '{}'; {}", what, ps.text, head,
                                   sc.doc->name, hint_or_list(head, names, "blocks")));
  return std::nullopt;
}

std::optional<Source> Compiler::resolve_input(Scope& sc, const std::string& name) {
  if (auto it = sc.inputs.find(name); it != sc.inputs.end()) return it->second;
  const InputDecl& decl =
      *std::find_if(sc.doc->inputs.begin(), sc.doc->inputs.end(), [&](auto& in) { return in.name == name; });
  std::optional<Source> src;
  const PinBinding* pb = nullptr;
  if (sc.inst)
    for (const auto& b : sc.inst->inputs)
      if (b.pin == name) pb = &b;
  if (pb) {
    src = resolve(*sc.parent, pb->source, decl.type, decl.unit,
                  fmt::format("{}.{} (sub-chart input, {})", sc.inst->name, name, type_name(decl.type)));
  } else if (decl.default_value) {
    src = Source{constant(decl.type, *decl.default_value), -1, decl.unit, "default", *decl.default_value};
  } else {
    diags_.error(sc.inst->loc, fmt::format("<subchart> '{}': input '{}' ({}) is not connected and has no default; "
                                           "add <pin name=\"{}\" from=\"...\"/>",
                                           sc.inst->name, name, type_name(decl.type), name));
  }
  if (src) src->unit = src->unit.empty() ? decl.unit : src->unit;
  sc.inputs[name] = src;
  return src;
}

std::optional<Source> Compiler::resolve_output(Scope& sc, const std::string& name) {
  if (auto it = sc.outputs.find(name); it != sc.outputs.end()) return it->second;
  const OutputDecl& decl =
      *std::find_if(sc.doc->outputs.begin(), sc.doc->outputs.end(), [&](auto& o) { return o.name == name; });
  if (!decl.from) return std::nullopt;
  if (!sc.resolving.insert(name).second) {
    diags_.error(decl.loc, fmt::format("<output> '{}': its from= leads back to itself", name));
    return std::nullopt;
  }
  auto src = resolve(sc, *decl.from, decl.type, decl.unit,
                     fmt::format("output {}{} ({})", sc.prefix, name, type_name(decl.type)));
  sc.resolving.erase(name);
  // The output's declared unit is what its readers see, as an input's is (a block's Y has none).
  if (src) src->unit = src->unit.empty() ? decl.unit : src->unit;
  sc.outputs[name] = src;
  return src;
}

void Compiler::bind_top_outputs() {
  for (const auto& o : doc_.outputs)
    if (auto src = resolve_output(top_, o.name)) {
      out_->outputs.push_back({o.name, src->slot, o.unit});
      out_->signals.push_back({o.name, src->slot, o.unit});
    }
}

}  // namespace fbc::compile_detail
