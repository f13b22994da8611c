#include "engine/compiler.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <span>

#include <fmt/format.h>

#include "engine/loader.hpp"
#include "engine/name_index.hpp"
#include "engine/registry.hpp"
#include "engine/text.hpp"
#include "engine/units.hpp"

namespace fbc {

namespace {

// A resolved value source: the slot a pin reads, and the block that writes it.
struct Source {
  Slot slot;
  int owner = -1;
  std::string unit;
  std::string name;  // how the user named it, for messages
  std::optional<double> value;  // known at compile time: a literal, default or parameter
};

struct Scope;

struct FlatBlock {
  const BlockDecl* decl = nullptr;
  const BlockType* type = nullptr;
  Scope* scope = nullptr;
  int group_number = 0;
  std::uint32_t pin_begin = 0;  // its pins' entries start here in the compiler's per-pin arrays
  // Views of those arrays, set once every block is declared (the arrays no longer grow then).
  std::span<std::uint32_t> slots;           // per pin
  std::span<int> owners;                    // per pin: the block writing the slot read, or -1
  std::span<const PinBinding*> bindings;    // per pin: where it was set, or null
};

struct Scope {
  const ChartDoc* doc = nullptr;
  std::string prefix;
  Scope* parent = nullptr;
  const SubchartDecl* inst = nullptr;
  std::optional<int> group_override;
  std::map<std::string, int> params;  // name -> index in CompiledChart::params
  NameIndex blocks;                   // name -> flat block index
  std::vector<std::string_view> block_names;  // of blocks, sorted: made for the first hint that lists them
  std::map<std::string, std::unique_ptr<Scope>> subs;
  std::vector<std::variant<int, Scope*>> order;  // items in document order
  std::map<std::string, std::optional<Source>> inputs, outputs;  // resolved on demand
  std::set<std::string> resolving;                              // guards output chains
  // <use> elements of enclosing instances that reach below this scope, by path relative to it.
  std::vector<std::pair<std::string, const SubchartUse*>> uses;
  std::vector<const ParamOverride*> use_params;  // set on this scope by an enclosing <use>
};

std::string location_of_set(const std::string& name) { return "--set " + name; }

class Compiler {
 public:
  Compiler(const ChartDoc& doc, const CompileOptions& opt, Diagnostics& d) : doc_(doc), opt_(opt), diags_(d) {}

  std::shared_ptr<const CompiledChart> run() {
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
    build_sequences();
    if (diags_.error_count() > errors_before) return nullptr;
    report_feedback();
    finish();
    check_experiment();
    if (diags_.error_count() > errors_before) return nullptr;
    return out_;
  }

 private:
  // Blocks in the chart and its sub-charts, once per instance: a guess for sizing, so it
  // looks at no more than `budget` declarations (sub-charts used many times over many
  // levels multiply).
  static std::size_t count_blocks(const ChartDoc& d, std::size_t& budget) {
    std::size_t n = 0;
    for (const auto& item : d.items) {
      if (budget == 0) break;
      --budget;
      if (std::holds_alternative<BlockDecl>(item)) ++n;
      else if (const auto& s = std::get<SubchartDecl>(item); s.chart) n += count_blocks(*s.chart, budget);
    }
    return n;
  }

  // ---- clock and groups ----------------------------------------------------
  bool check_clock_and_groups() {
    if (!doc_.base_clock_ns) {
      diags_.error(doc_.loc, "<chart>: missing attribute 'baseClock' (the drive's basic sampling time, e.g. 125us)");
      return false;
    }
    out_->base_clock_ns = *doc_.base_clock_ns;
    if (doc_.groups.empty()) {
      diags_.error(doc_.loc, "<chart>: no runtime groups; add <runtimeGroups><group number=\"1\" sampling=\"1ms\"/>"
                             "</runtimeGroups>");
      return false;
    }
    bool ok = true;
    for (const auto& gd : doc_.groups) {
      GroupDecl g = gd;
      if (!g.sampling_param.empty()) {
        const auto ns = sampling_from_param(g);
        if (!ns) {
          ok = false;
          continue;
        }
        g.sampling_ns = *ns;
      }
      if (g.sampling_ns % out_->base_clock_ns != 0) {
        const std::int64_t n = g.sampling_ns / out_->base_clock_ns;
        diags_.error(g.sampling_loc,
                     fmt::format("<group> {}: sampling time {} is not a multiple of the base clock {}; nearest: {} "
                                 "or {}",
                                 g.number, format_duration(g.sampling_ns), format_duration(out_->base_clock_ns),
                                 format_duration(std::max<std::int64_t>(n, 1) * out_->base_clock_ns),
                                 format_duration((n + 1) * out_->base_clock_ns)));
        ok = false;
        continue;
      }
      CompiledGroup cg;
      cg.number = g.number;
      cg.sampling_ns = g.sampling_ns;
      cg.sampling_param = g.sampling_param;
      cg.period_ticks = g.sampling_ns / out_->base_clock_ns;
      out_->groups.push_back(cg);
    }
    // Within a tick the faster group runs first; equal sampling times in numerical order.
    std::stable_sort(out_->groups.begin(), out_->groups.end(), [](const auto& a, const auto& b) {
      return a.sampling_ns != b.sampling_ns ? a.sampling_ns < b.sampling_ns : a.number < b.number;
    });
    return ok;
  }

  // sampling="Ts": the value of parameter Ts (or its --set override), in whole ns.
  std::optional<std::int64_t> sampling_from_param(const GroupDecl& g) {
    const auto p = std::find_if(doc_.params.begin(), doc_.params.end(),
                                [&](const ParamDecl& d) { return d.name == g.sampling_param; });
    if (p == doc_.params.end()) {
      std::vector<std::string_view> names;
      for (const auto& d : doc_.params) names.push_back(d.name);
      diags_.error(g.sampling_loc, fmt::format("<group> {}: sampling=\"{}\" is neither a time (1ms, 250us) nor a "
                                               "parameter of the chart; {}",
                                               g.number, g.sampling_param,
                                               hint_or_list(g.sampling_param, names, "parameters")));
      return std::nullopt;
    }
    if (p->unit != "s" || (p->type != DataType::REAL && p->type != DataType::LREAL)) {
      diags_.error(g.sampling_loc, fmt::format("<group> {}: parameter '{}' sets a sampling time, so it must be REAL "
                                               "or LREAL in unit s (it is {}{})",
                                               g.number, p->name, type_name(p->type),
                                               p->unit.empty() ? " without unit" : " in " + p->unit));
      return std::nullopt;
    }
    double value = p->value;
    if (auto it = opt_.overrides.find(p->name); it != opt_.overrides.end()) {
      std::string why;
      const auto v = parse_literal(it->second, DataType::LREAL, "s", &why);
      if (!v) return std::nullopt;  // reported where the parameter is declared
      value = *v;
    }
    if (!(std::abs(value) < 9.2e9)) {  // 292 years: beyond whole nanoseconds in 64 bits
      diags_.error(g.sampling_loc, fmt::format("<group> {}: parameter '{}' = {} s is too long for a sampling time",
                                               g.number, p->name, value));
      return std::nullopt;
    }
    // A REAL parameter holds 1 ms as 1.0000000475e-3 s: round to whole ns within float precision.
    const double ns = std::round(value * 1e9);
    if (ns <= 0 || std::abs(value * 1e9 - ns) > 1e-6 * ns) {
      diags_.error(g.sampling_loc, fmt::format("<group> {}: parameter '{}' = {} s is not a positive whole number of "
                                               "nanoseconds",
                                               g.number, p->name, value));
      return std::nullopt;
    }
    return static_cast<std::int64_t>(ns);
  }

  int group_index(int number) const {
    for (std::size_t k = 0; k < out_->groups.size(); ++k)
      if (out_->groups[k].number == number) return static_cast<int>(k);
    return -1;
  }

  std::string groups_list() const {
    std::string s;
    for (const auto& g : doc_.groups) {
      if (!s.empty()) s += ", ";
      s += fmt::format("{} ({})", g.number, format_duration(g.sampling_ns));
    }
    return s;
  }

  // ---- slots ---------------------------------------------------------------
  Slot alloc(DataType t) { return {t, out_->slot_counts[static_cast<int>(t)]++}; }

  // A literal's slot. Fixed unless it is a top interface input (written from outside).
  Slot constant(DataType t, double v, bool fixed = true) {
    const Slot s = alloc(t);
    out_->initial.push_back({s, v});
    if (fixed) fixed_.push_back(s);
    return s;
  }

  SourceLoc cli_loc(const std::string& name) const {
    return {intern_file_name(location_of_set(name)), 0, 0};
  }

  std::string hint_or_list(std::string_view name, const std::vector<std::string_view>& names,
                           std::string_view what) const {
    if (diags_.full()) return {};  // the message is only counted
    std::string h = did_you_mean(name, names);
    if (!h.empty()) return h;
    if (names.empty()) return fmt::format("it has no {}", what);
    if (names.size() > 12) return fmt::format("it has {} {}", names.size(), what);
    return fmt::format("valid: {}", join_quoted(names));
  }

  // ---- declare: parameters, blocks and their outputs, sub-charts -----------
  void declare_top_inputs() {
    for (const auto& in : doc_.inputs) {
      const Slot s = constant(in.type, in.default_value.value_or(0.0), false);
      top_.inputs[in.name] = Source{s, -1, in.unit, in.name, std::nullopt};
      out_->inputs.push_back({in.name, s, in.unit});
      out_->signals.push_back({in.name, s, in.unit});
    }
  }

  void declare_params(Scope& sc) {
    for (const auto& p : sc.doc->params) {
      const std::string qname = sc.prefix + p.name;
      const ParamOverride* ov = nullptr;
      if (sc.inst)
        for (const auto& o : sc.inst->params)
          if (o.name == p.name) ov = &o;
      if (ov && ov->source.kind == PinSource::Kind::Param) {
        // Bound to a parameter of the including chart: one value, set there.
        const auto src = resolve_param(*sc.parent, ov->source, p.type, p.unit, fmt::format("<param> {}", qname));
        if (src) sc.params[p.name] = param_index_of(src->slot);
        if (opt_.overrides.count(qname)) {
          used_overrides_.insert(qname);
          diags_.error(cli_loc(qname), fmt::format("--set {}: '{}' is bound to parameter '{}' of the including "
                                                   "chart; set that one",
                                                   qname, qname, ov->source.text));
        }
        continue;
      }
      for (const ParamOverride* u : sc.use_params)
        if (u->name == p.name) ov = u;  // an enclosing <use> has the last word
      double value = p.value;
      std::string why;
      if (ov) {
        if (auto v = parse_literal(ov->source.text, p.type, p.unit, &why)) value = *v;
        else diags_.error(ov->source.loc, fmt::format("<param> {}: {}", qname, why));
      }
      if (auto it = opt_.overrides.find(qname); it != opt_.overrides.end()) {
        used_overrides_.insert(qname);
        if (auto v = parse_literal(it->second, p.type, p.unit, &why)) value = *v;
        else diags_.error(cli_loc(qname), fmt::format("--set {}={}: {}", qname, it->second, why));
      }
      const Slot s = alloc(p.type);
      sc.params[p.name] = static_cast<int>(out_->params.size());
      const bool structural = !sc.parent && std::any_of(doc_.groups.begin(), doc_.groups.end(), [&](auto& g) {
        return g.sampling_param == p.name;
      });
      out_->params.push_back({qname, p.type, p.unit, s, value, p.doc, structural});
      out_->signals.push_back({qname, s, p.unit});
    }
    std::vector<const ParamOverride*> given = sc.use_params;
    if (sc.inst)
      for (const auto& o : sc.inst->params) given.push_back(&o);
    for (const ParamOverride* o : given)
      if (!std::any_of(sc.doc->params.begin(), sc.doc->params.end(), [&](auto& p) { return p.name == o->name; })) {
        std::vector<std::string_view> names;
        for (const auto& p : sc.doc->params) names.push_back(p.name);
        diags_.error(o->loc, fmt::format("<param> {}: sub-chart '{}' ({}) has no parameter '{}'; {}", o->name,
                                         sc.prefix.substr(0, sc.prefix.size() - 1), sc.doc->name, o->name,
                                         hint_or_list(o->name, names, "parameters")));
      }
  }

  int param_index_of(Slot s) const {
    for (std::size_t k = 0; k < out_->params.size(); ++k)
      if (out_->params[k].slot == s) return static_cast<int>(k);
    return -1;
  }

  std::optional<int> block_group(const Scope& sc, const BlockDecl& b) {
    if (sc.group_override) return sc.group_override;
    std::optional<int> g = b.group;
    if (!g) {
      if (sc.doc->groups.size() != 1) {
        diags_.error(b.loc, fmt::format("<block> '{}': missing attribute 'group'; this chart has runtime groups {}",
                                        b.name, groups_list()));
        return std::nullopt;
      }
      g = sc.doc->groups.front().number;  // the chart's only group
    }
    if (group_index(*g) < 0) {
      diags_.error(b.group_loc, fmt::format("<block> '{}': runtime group {} is not defined; defined: {}", b.name, *g,
                                            groups_list()));
      return std::nullopt;
    }
    if (sc.parent) {
      // Sub-chart group numbers name the including chart's groups; the times must agree.
      const auto own = std::find_if(sc.doc->groups.begin(), sc.doc->groups.end(),
                                    [&](auto& gd) { return gd.number == *g; });
      const auto& top = out_->groups[static_cast<std::size_t>(group_index(*g))];
      // A sub-chart group timed by a parameter (sampling="Ts") takes the including chart's time.
      if (own != sc.doc->groups.end() && own->sampling_param.empty() && own->sampling_ns != top.sampling_ns) {
        diags_.error(b.group_loc,
                     fmt::format("<block> '{}': group {} is {} in this sub-chart but {} in the chart that runs it; "
                                 "give the <subchart> a group=\"...\" or make the times equal",
                                 b.name, *g, format_duration(own->sampling_ns), format_duration(top.sampling_ns)));
        return std::nullopt;
      }
    }
    return g;
  }

  void declare(Scope& sc) {
    if (std::find(out_->files.begin(), out_->files.end(), sc.doc->path) == out_->files.end())
      out_->files.push_back(sc.doc->path);
    declare_params(sc);
    for (const auto& [path, use] : sc.uses) pending_uses_.push_back({use, path, &sc});
    for (const auto& item : sc.doc->items) {
      if (const auto* b = std::get_if<BlockDecl>(&item)) {
        declare_block(sc, *b);
      } else {
        const auto& s = std::get<SubchartDecl>(item);
        auto child = std::make_unique<Scope>();
        child->doc = s.chart.get();
        // Enclosing <use> elements: one naming this instance replaces its file or sets its
        // parameters; one naming a path below it is handed down.
        for (const auto& [path, use] : sc.uses) {
          if (path == s.name) {
            if (use->chart) child->doc = use->chart.get();
            for (const auto& p : use->params) child->use_params.push_back(&p);
          } else if (path.rfind(s.name + ".", 0) == 0) {
            child->uses.emplace_back(path.substr(s.name.size() + 1), use);
          }
        }
        for (const auto& u : s.uses) child->uses.emplace_back(u.path, &u);
        if (!child->doc) continue;
        child->prefix = sc.prefix + s.name + ".";
        child->parent = &sc;
        child->inst = &s;
        child->group_override = sc.group_override;
        if (!child->group_override && s.group) {
          if (group_index(*s.group) < 0)
            diags_.error(s.group_loc, fmt::format("<subchart> '{}': runtime group {} is not defined; defined: {}",
                                                  s.name, *s.group, groups_list()));
          else
            child->group_override = s.group;
        }
        Scope* raw = child.get();
        sc.subs[s.name] = std::move(child);
        sc.order.emplace_back(raw);
        declare(*raw);
      }
    }
  }

  void declare_block(Scope& sc, const BlockDecl& b) {
    const BlockType* type = BlockRegistry::global().find(b.type);
    if (!type) {
      const auto near = BlockRegistry::global().nearest(b.type);
      std::vector<std::string_view> v(near.begin(), near.end());
      diags_.error(b.type_loc, fmt::format("<block> '{}': unknown block type '{}'; {}", b.name, b.type,
                                           v.empty() ? std::string("run 'fbchart blocks' for the list")
                                                     : "nearest: " + join_quoted(v)));
      return;
    }
    const auto g = block_group(sc, b);
    FlatBlock fb;
    fb.decl = &b;
    fb.type = type;
    fb.scope = &sc;
    fb.group_number = g.value_or(0);
    fb.pin_begin = static_cast<std::uint32_t>(pin_slot_.size());
    const int index = static_cast<int>(flat_.size());
    for (std::size_t k = 0; k < type->pins.size(); ++k) {
      const PinSpec& p = type->pins[k];
      pin_slot_.push_back(0);
      pin_owner_.push_back(-1);
      pin_binding_.push_back(nullptr);
      if (p.dir != PinDir::Out) continue;
      const Slot s = alloc(p.type);
      pin_slot_.back() = s.index;
      pin_owner_.back() = index;
      out_->initial.push_back({s, p.init});
    }
    sc.blocks.insert(b.name, index);
    sc.order.emplace_back(index);
    flat_.push_back(std::move(fb));
  }

  // A <use> whose path leads to no sub-chart instance, at the level where it goes astray.
  void report_unused_uses() {
    for (const auto& [use, path, scope] : pending_uses_) {
      const std::string head = path.substr(0, path.find('.'));
      if (scope->subs.count(head)) continue;
      std::vector<std::string_view> names;
      for (const auto& [n, sub] : scope->subs) names.push_back(n);
      diags_.error(use->loc, fmt::format("<use> subchart=\"{}\": no sub-chart instance '{}' in chart '{}'; {}",
                                         use->path, head, scope->doc->name, hint_or_list(head, names, "sub-charts")));
    }
  }

  // ---- bind: every input pin to its source ---------------------------------
  void bind(Scope& sc) {
    for (const auto& item : sc.order) {
      if (std::holds_alternative<int>(item)) bind_block(flat_[static_cast<std::size_t>(std::get<int>(item))]);
      else bind(*std::get<Scope*>(item));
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

  void bind_block(FlatBlock& fb) {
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
        src = resolve(*fb.scope, pb->source, p.type, p.unit, what);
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

  // A constant or parameter on an input must lie in the range the block declares.
  void check_range(const PinSpec& p, double v, const PinSource& ps, const Subject& what) {
    if (v >= p.min && v <= p.max) return;
    diags_.error(ps.loc, fmt::format("{}: value {} is outside the accepted range {} ... {}{}", what, v, p.min, p.max,
                                     p.unit.empty() ? "" : fmt::format(" {}", p.unit)));
  }

  bool check_type(const Source& src, DataType want, std::string_view want_unit, const PinSource& ps,
                  const Subject& what) {
    if (src.slot.type != want) {
      diags_.error(ps.loc, fmt::format("{}: type mismatch: '{}' is {}, the input is {}; no implicit conversion, "
                                       "insert a conversion block",
                                       what, src.name, type_name(src.slot.type), type_name(want)));
      return false;
    }
    if (!src.unit.empty() && !want_unit.empty() && src.unit != want_unit) {
      diags_.error(ps.loc, fmt::format("{}: unit mismatch: '{}' is in {}, the input takes {}; convert it first",
                                       what, src.name, src.unit, want_unit));
      return false;
    }
    return true;
  }

  std::optional<Source> resolve_param(Scope& sc, const PinSource& ps, DataType want, std::string_view unit,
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

  std::optional<Source> resolve(Scope& sc, const PinSource& ps, DataType want, std::string_view unit,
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
      case PinSource::Kind::Param: return resolve_param(sc, ps, want, unit, what);
      case PinSource::Kind::Input: {
        const auto decl = std::find_if(sc.doc->inputs.begin(), sc.doc->inputs.end(),
                                       [&](auto& in) { return in.name == ps.text; });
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

  std::optional<Source> resolve_from(Scope& sc, const PinSource& ps, const Subject& what) {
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
    std::vector<std::string_view> names;
    if (!diags_.full()) {  // else the hint is not shown: spare the list of every block
      if (sc.block_names.empty()) {  // sorted once per scope: a chart may name a hundred wrong blocks
        sc.block_names = sc.blocks.names();
        std::sort(sc.block_names.begin(), sc.block_names.end());
      }
      names = sc.block_names;
      for (const auto& [n, i] : sc.subs) names.push_back(n);
    }
    diags_.error(ps.loc, fmt::format("{}: from=\"{}\": no block or sub-chart '{}' in chart '{}'; {}", what, ps.text,
                                     head, sc.doc->name, hint_or_list(head, names, "blocks")));
    return std::nullopt;
  }

  std::optional<Source> resolve_input(Scope& sc, const std::string& name) {
    if (auto it = sc.inputs.find(name); it != sc.inputs.end()) return it->second;
    const InputDecl& decl = *std::find_if(sc.doc->inputs.begin(), sc.doc->inputs.end(),
                                          [&](auto& in) { return in.name == name; });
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

  std::optional<Source> resolve_output(Scope& sc, const std::string& name) {
    if (auto it = sc.outputs.find(name); it != sc.outputs.end()) return it->second;
    const OutputDecl& decl = *std::find_if(sc.doc->outputs.begin(), sc.doc->outputs.end(),
                                           [&](auto& o) { return o.name == name; });
    if (!decl.from) return std::nullopt;
    if (!sc.resolving.insert(name).second) {
      diags_.error(decl.loc, fmt::format("<output> '{}': its from= leads back to itself", name));
      return std::nullopt;
    }
    auto src = resolve(sc, *decl.from, decl.type, decl.unit,
                       fmt::format("output {}{} ({})", sc.prefix, name, type_name(decl.type)));
    sc.resolving.erase(name);
    sc.outputs[name] = src;
    return src;
  }

  void bind_top_outputs() {
    for (const auto& o : doc_.outputs)
      if (auto src = resolve_output(top_, o.name)) {
        out_->outputs.push_back({o.name, src->slot, o.unit});
        out_->signals.push_back({o.name, src->slot, o.unit});
      }
  }

  // ---- run sequence --------------------------------------------------------
  std::vector<int> local_sequence(Scope& sc, int group) {
    // A unit is a block, or a sub-chart's whole sequence: its blocks are members[first, second).
    std::vector<int> members;
    std::vector<std::pair<std::size_t, std::size_t>> units;
    std::vector<const BlockDecl*> explicit_at;
    for (const auto& item : sc.order) {
      if (std::holds_alternative<int>(item)) {
        const int id = std::get<int>(item);
        const FlatBlock& fb = flat_[static_cast<std::size_t>(id)];
        if (fb.group_number != group) continue;
        units.emplace_back(members.size(), members.size() + 1);
        members.push_back(id);
        explicit_at.push_back(fb.decl->seq ? fb.decl : nullptr);
      } else {
        const auto seg = local_sequence(*std::get<Scope*>(item), group);
        if (seg.empty()) continue;
        units.emplace_back(members.size(), members.size() + seg.size());
        members.insert(members.end(), seg.begin(), seg.end());
        explicit_at.push_back(nullptr);
      }
    }
    const std::size_t n = units.size();
    std::vector<int> placed(n, -1);
    for (std::size_t k = 0; k < n; ++k) {
      const BlockDecl* d = explicit_at[k];
      if (!d) continue;
      const std::size_t pos = static_cast<std::size_t>(*d->seq - 1);
      if (pos >= n) {
        diags_.error(d->seq_loc, fmt::format("<block> '{}': seq={} but group {} of chart '{}' runs only {} "
                                             "block(s) here; use 1 ... {}",
                                             d->name, *d->seq, group, sc.doc->name, n, n));
      } else if (placed[pos] >= 0) {
        const BlockDecl* other = explicit_at[static_cast<std::size_t>(placed[pos])];
        diags_.error(d->seq_loc, fmt::format("<block> '{}': seq={} is also given to '{}'; each position once",
                                             d->name, *d->seq, other->name));
      } else {
        placed[pos] = static_cast<int>(k);
      }
    }
    std::vector<bool> is_placed(n, false);
    for (int u : placed)
      if (u >= 0) is_placed[static_cast<std::size_t>(u)] = true;
    std::size_t next = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (is_placed[k]) continue;
      while (next < n && placed[next] >= 0) ++next;
      if (next < n) placed[next] = static_cast<int>(k);
    }
    std::vector<int> seq;
    seq.reserve(members.size());
    for (int u : placed)
      if (u >= 0) {
        const auto [first, last] = units[static_cast<std::size_t>(u)];
        seq.insert(seq.end(), members.begin() + static_cast<std::ptrdiff_t>(first),
                   members.begin() + static_cast<std::ptrdiff_t>(last));
      }
    return seq;
  }

  // Calls fn(v, k, u) for every input pin k of block v that reads an output of
  // block u in the same group. Inputs of plant models don't count: a plant
  // samples them, it is no algebraic path.
  template <class Fn> void for_each_group_edge(Fn fn) const {
    for (std::size_t v = 0; v < flat_.size(); ++v) {
      const FlatBlock& fb = flat_[v];
      if (fb.type->plant) continue;
      for (std::size_t k = 0; k < fb.owners.size(); ++k) {
        const int u = fb.owners[k];
        if (fb.type->pins[k].dir != PinDir::In || u < 0) continue;
        if (flat_[static_cast<std::size_t>(u)].group_number != fb.group_number) continue;
        fn(static_cast<int>(v), k, u);
      }
    }
  }

  // Who reads each block within its group, in one array (a vector per block was an allocation
  // per block): readers_of(u) is reader_[reader_begin_[u], reader_end_[u]), each reader once.
  void build_readers() {
    reader_begin_.assign(flat_.size() + 1, 0);
    for_each_group_edge([&](int, std::size_t, int u) { ++reader_begin_[static_cast<std::size_t>(u) + 1]; });
    for (std::size_t u = 0; u < flat_.size(); ++u) reader_begin_[u + 1] += reader_begin_[u];
    reader_end_.assign(reader_begin_.begin(), reader_begin_.end() - 1);
    reader_.assign(reader_begin_.back(), 0);
    // Edges come by reader: a reader with several pins on one block repeats only back to back.
    for_each_group_edge([&](int v, std::size_t, int u) {
      const auto b = reader_begin_[static_cast<std::size_t>(u)];
      auto& e = reader_end_[static_cast<std::size_t>(u)];
      if (e == b || reader_[e - 1] != v) reader_[e++] = v;
    });
  }
  std::span<const int> readers_of(int u) const {
    const auto k = static_cast<std::size_t>(u);
    return {reader_.data() + reader_begin_[k], reader_end_[k] - reader_begin_[k]};
  }

  void build_sequences() {
    build_readers();
    const bool dataflow = opt_.dataflow || doc_.order == Ordering::DataFlow;
    for (auto& g : out_->groups) {
      std::vector<int> seq = local_sequence(top_, g.number);
      if (dataflow) seq = dataflow_order(seq);
      for (int id : seq) g.sequence.push_back(static_cast<std::uint32_t>(id));
    }
  }

  // Stable topological order: among the blocks whose inputs are ready, the one
  // earliest in the chart runs first; a loop is broken at its earliest block.
  std::vector<int> dataflow_order(const std::vector<int>& seq) {
    // Work in positions 0..n-1 of the chart order; a min-heap picks the earliest ready one.
    const std::size_t n = seq.size();
    std::vector<int> pos(flat_.size(), -1);
    for (std::size_t k = 0; k < n; ++k) pos[static_cast<std::size_t>(seq[k])] = static_cast<int>(k);
    std::vector<int> indeg(n, 0);
    for (std::size_t k = 0; k < n; ++k)
      for (int v : readers_of(seq[k]))
        if (v != seq[k]) ++indeg[static_cast<std::size_t>(pos[static_cast<std::size_t>(v)])];
    std::vector<int> ready;
    auto later = [](int a, int b) { return a > b; };
    for (std::size_t k = 0; k < n; ++k)
      if (indeg[k] == 0) ready.push_back(static_cast<int>(k));
    std::make_heap(ready.begin(), ready.end(), later);
    std::vector<bool> done(n, false);
    std::vector<int> out;
    out.reserve(n);
    std::size_t scan = 0;  // earliest position possibly not done, for breaking loops
    while (out.size() < n) {
      int k = -1;
      while (!ready.empty()) {
        std::pop_heap(ready.begin(), ready.end(), later);
        const int c = ready.back();
        ready.pop_back();
        if (!done[static_cast<std::size_t>(c)]) {
          k = c;
          break;
        }
      }
      if (k < 0) {
        while (done[scan]) ++scan;
        k = static_cast<int>(scan);
      }
      done[static_cast<std::size_t>(k)] = true;
      const int u = seq[static_cast<std::size_t>(k)];
      out.push_back(u);
      for (int v : readers_of(u)) {
        const auto pv = static_cast<std::size_t>(pos[static_cast<std::size_t>(v)]);
        if (v != u && !done[pv] && --indeg[pv] == 0) {
          ready.push_back(static_cast<int>(pv));
          std::push_heap(ready.begin(), ready.end(), later);
        }
      }
    }
    return out;
  }

  void report_feedback() {
    std::vector<int> pos(flat_.size(), -1);
    for (const auto& g : out_->groups)
      for (std::size_t k = 0; k < g.sequence.size(); ++k) pos[g.sequence[k]] = static_cast<int>(k);
    std::set<std::set<int>> reported;
    for_each_group_edge([&](int v, std::size_t k, int u) {
      const FlatBlock& fb = flat_[static_cast<std::size_t>(v)];
      const PinBinding* binding = fb.bindings[k];
      const bool intended = binding && binding->feedback;
      if (pos[u] < pos[v]) {
        if (intended)
          diags_.warning(binding->loc, fmt::format("{}.{} is marked feedback=\"true\" but reads {} of the current "
                                                   "cycle ('{}' runs first); drop the mark",
                                                   qualified(fb), fb.type->pins[k].name,
                                                   qualified(flat_[static_cast<std::size_t>(u)]),
                                                   qualified(flat_[static_cast<std::size_t>(u)])));
        return;
      }
      if (intended) return;
      const FlatBlock& src = flat_[static_cast<std::size_t>(u)];
      const std::string pin = qualified(fb) + "." + std::string(fb.type->pins[k].name);
      const std::string from = qualified(src);
      const SourceLoc at = binding ? binding->loc : fb.decl->loc;
      if (diags_.full()) {  // only counted: spare the loop search, a path search per edge
        diags_.warning(at, {});
        return;
      }
      const auto loop = find_path(v, u);
      if (loop.empty()) {
        diags_.warning(at, fmt::format("{} reads {} of the previous cycle: '{}' runs after '{}' in group {} "
                                       "(one-cycle delay); move it earlier or use order=\"dataflow\"",
                                       pin, from, from, qualified(fb), fb.group_number));
        return;
      }
      if (!reported.insert(std::set<int>(loop.begin(), loop.end())).second) return;
      std::string chain;
      for (int b : loop) chain += qualified(flat_[static_cast<std::size_t>(b)]) + " -> ";
      chain += qualified(fb);
      diags_.warning(at, fmt::format("feedback loop {} in group {}: {} reads {} of the previous cycle (one-cycle "
                                     "delay); mark the pin feedback=\"true\" if that is intended",
                                     chain, fb.group_number, pin, from));
    });
  }

  // Blocks on a data-flow path from `from` to `to` within the group, both included; empty if none.
  std::vector<int> find_path(int from, int to) const {
    std::map<int, int> prev;
    std::deque<int> q{from};
    prev[from] = -1;
    while (!q.empty()) {
      const int u = q.front();
      q.pop_front();
      if (u == to) {
        std::vector<int> path;
        for (int x = to; x != -1; x = prev[x]) path.push_back(x);
        std::reverse(path.begin(), path.end());
        return path;
      }
      for (int v : readers_of(u))
        if (!prev.count(v)) {
          prev[v] = u;
          q.push_back(v);
        }
    }
    return {};
  }

  std::string qualified(const FlatBlock& fb) const { return fb.scope->prefix + fb.decl->name; }

  // The experiment's signal names must exist; its times must fit the base clock.
  void check_experiment() {
    if (!doc_.experiment) return;
    const ExperimentSpec& x = *doc_.experiment;
    std::vector<std::string> all;  // only when a name is wrong
    std::vector<std::string_view> names;
    auto check = [&](const std::string& name, std::string_view role) {
      if (name.empty() || out_->find_signal(name)) return;
      if (all.empty()) {
        all = out_->signal_names();
        names.assign(all.begin(), all.end());
      }
      const std::string hint = did_you_mean(name, names);
      diags_.error(x.loc, fmt::format("<experiment>: {}=\"{}\" is no signal of chart '{}'{}", role, name, doc_.name,
                                      hint.empty() ? "; signals are block.PIN, interface and parameter names"
                                                   : "; " + hint));
    };
    for (const auto& t : x.trace) check(t, "trace");
    check(x.speed_ref, "speedRef");
    check(x.speed_actual, "speedActual");
    check(x.speed_emulated, "speedEmulated");
    check(x.torque_dut, "torqueDut");
    check(x.torque_dyno, "torqueDyno");
    check(x.saturated, "saturated");
    for (const auto& [v, what] : {std::pair{x.duration_ns, "duration"}, std::pair{x.sample_ns, "sample"}})
      if (v && *v % out_->base_clock_ns != 0)
        diags_.error(x.loc, fmt::format("<experiment>: {} {} is not a whole number of base-clock ticks ({})", what,
                                        format_duration(*v), format_duration(out_->base_clock_ns)));
    out_->experiment = x;
  }

  // ---- output --------------------------------------------------------------
  // A name's first 8 bytes, big-endian in an integer: it decides most name
  // comparisons of a sort without touching the strings.
  static std::uint64_t name_prefix(std::string_view n) {
    std::uint64_t p = 0;
    for (std::size_t i = 0; i < 8; ++i) p = (p << 8) | (i < n.size() ? static_cast<unsigned char>(n[i]) : 0u);
    return p;
  }
  struct NameKey {
    std::uint64_t prefix;
    std::string_view name;
    std::uint32_t index;
    bool operator<(const NameKey& o) const {
      if (prefix != o.prefix) return prefix < o.prefix;
      const int c = name.compare(o.name);
      return c != 0 ? c < 0 : index < o.index;
    }
  };

  void finish() {
    std::size_t state = 0;
    // Sized up front: at 100 000 blocks the regrowth of these was most of the compile time.
    out_->blocks.reserve(flat_.size());
    out_->pin_fixed.reserve(pin_slot_.size());
    std::vector<std::uint8_t> is_fixed[kDataTypeCount];
    for (int t = 0; t < kDataTypeCount; ++t) is_fixed[t].assign(out_->slot_counts[t], 0);
    for (const Slot& s : fixed_) is_fixed[static_cast<int>(s.type)][s.index] = 1;
    for (const auto& fb : flat_) {
      CompiledBlock cb;
      cb.name = qualified(fb);
      cb.type = fb.type;
      cb.group = group_index(fb.group_number);
      cb.pin_begin = fb.pin_begin;
      cb.loc = fb.decl->loc;
      if (fb.type->state_size) {
        const std::size_t a = fb.type->state_align;
        state = (state + a - 1) / a * a;
        cb.state_offset = state;
        state += fb.type->state_size;
      }
      for (std::size_t k = 0; k < fb.slots.size(); ++k) {
        const PinSpec& p = fb.type->pins[k];
        out_->pin_fixed.push_back(p.dir == PinDir::In && is_fixed[static_cast<int>(p.type)][fb.slots[k]]);
      }
      out_->blocks.push_back(std::move(cb));
    }
    out_->state_size = state;
    // Declared in flat order, so the per-pin slots are already the compiled chart's, at each block's pin_begin.
    out_->pin_slots = std::move(pin_slot_);
    sort_signals();
  }

  // The non-connector signals by name (equal names: the one declared first), and the blocks by
  // name, through which find_signal reaches every connector.
  void sort_signals() {
    std::stable_sort(out_->signals.begin(), out_->signals.end(),
                     [](const auto& a, const auto& b) { return a.name < b.name; });
    std::vector<NameKey> keys;
    keys.reserve(out_->blocks.size());
    for (std::size_t k = 0; k < out_->blocks.size(); ++k)
      keys.push_back({name_prefix(out_->blocks[k].name), out_->blocks[k].name, static_cast<std::uint32_t>(k)});
    std::sort(keys.begin(), keys.end());
    out_->blocks_by_name.reserve(keys.size());
    for (const NameKey& key : keys) out_->blocks_by_name.push_back(key.index);
  }

  const ChartDoc& doc_;
  const CompileOptions& opt_;
  Diagnostics& diags_;
  std::shared_ptr<CompiledChart> out_;
  Scope top_;
  std::vector<FlatBlock> flat_;
  std::vector<std::uint32_t> pin_slot_;           // per pin of every flat block, from FlatBlock::pin_begin
  std::vector<int> pin_owner_;
  std::vector<const PinBinding*> pin_binding_;
  std::vector<Slot> fixed_;  // slots of literals nothing writes
  std::set<std::string> used_overrides_;
  std::vector<int> reader_;
  std::vector<std::size_t> reader_begin_, reader_end_;
  struct PendingUse {
    const SubchartUse* use;
    std::string path;  // relative to scope
    const Scope* scope;
  };
  std::vector<PendingUse> pending_uses_;
};

}  // namespace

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
  return SignalInfo{std::string(wanted), pin_slot(cb, k), std::string(cb.type->pins[static_cast<std::size_t>(k)].unit)};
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
  Compiler c(chart, options, diags);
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
