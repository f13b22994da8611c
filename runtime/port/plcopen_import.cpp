// PLCopen FBD programs into chart files. Each program a task runs becomes the
// blocks of one runtime group at the task's interval; IEC standard functions
// become free blocks by the recipes of plcopen_iec; user function blocks become
// sub-chart files; variables become the interface, parameters or wires. What
// cannot be represented is an error at its place in the PLCopen file, never a
// chart that computes something else.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <tuple>

#include "engine/registry.hpp"
#include "engine/text.hpp"
#include "engine/units.hpp"
#include "runtime/port/document.hpp"
#include "runtime/port/plcopen.hpp"
#include "runtime/port/plcopen_iec.hpp"
#include "runtime/port/plcopen_source.hpp"

namespace fbc::port {

namespace {

using plc::Elem;
using plc::ElemKind;
using plc::Pou;
using plc::Var;
using plc::VarKind;

using iec::upper;


// "PI test" -> "PI_test": a chart name is an identifier.
std::string as_identifier(std::string s) {
  for (auto& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) s = "_" + s;
  return s;
}

// What a connection point carries: a value the chart can write on a connector.
struct Val {
  enum class K { None, Const, Param, Input, Node };
  K k = K::None;
  std::string text;  // Const: chart literal; Param, Input: the name
  int node = -1;     // Node: the writing node
  std::string pin;   // Node: its output
  bool feedback = false;  // a recipe's own loop
  std::optional<DataType> type;
  bool time = false;      // an IEC TIME, held as REAL seconds
  bool integer = false;   // an untyped whole-number literal
};

struct Node {
  std::string type;  // DCC type; empty for a sub-chart instance
  std::string file;  // sub-chart file
  std::string name;
  int group = 0;
  std::vector<std::pair<std::string, Val>> pins;
  std::vector<SourceLoc> pin_locs;
  SourceLoc loc;
  std::string comment;
  const BlockType* bt = nullptr;
  const Pou* fb = nullptr;  // sub-chart: its function block
  std::vector<std::string> bound_params;  // sub-chart: parameters bound to the including chart's
  int rank = -1;            // the place of its element in its body's run sequence
};

struct Param {
  std::string name;
  DataType type = DataType::REAL;
  std::string value, unit, doc;
  SourceLoc loc;
};
struct Signal {
  std::string name;
  DataType type = DataType::REAL;
  std::string unit, doc, bico, value;  // value: an input's default
  Val from;                            // an output's writer
  SourceLoc loc;
};
struct Group {
  int number = 0;
  std::string sampling;
  std::string comment;
  SourceLoc loc;
};

// One chart file being written: the top chart, or a function block's sub-chart.
struct Chart {
  std::string name, file, doc;
  std::string base_clock;
  std::vector<std::string> notes;
  std::vector<Group> groups;
  std::vector<Param> params;
  std::vector<Signal> inputs, outputs;
  std::vector<Node> nodes;
  std::vector<int> sequence;  // nodes as they run, every group
  std::set<std::string> names;
  std::string instance;  // a sub-chart fbchart exported: its instance path ("dyn.load")
  // Globals its body reads that belong to the including chart: each instance binds them
  // (true: a parameter, `<param name= param=>`; false: an input, `<pin name= input=>`).
  std::vector<std::pair<bool, std::string>> outer;

  std::string unique(std::string n) {
    if (!names.count(n)) {
      names.insert(n);
      return n;
    }
    for (int k = 2;; ++k)
      if (const std::string m = fmt::format("{}_{}", n, k); !names.count(m)) {
        names.insert(m);
        return m;
      }
  }
};

struct Importer;

// One POU's FBD body as it is written into a chart: a program instance in a group, or a
// function block's body in its sub-chart.
struct Body {
  const Pou* pou = nullptr;
  Chart* chart = nullptr;
  int group = 0;
  std::string prefix;  // of its node and local names, when two program instances share a chart
  std::map<std::string, const Elem*> by_id;
  std::map<std::string, const Elem*> connectors;
  std::map<std::string, std::vector<const Elem*>> writers;  // variable -> outVariable / inOutVariable
  std::map<std::string, const Elem*> instance_elem;         // FB instance name -> its block
  // Per block element: IEC output formal -> value; the nodes it emits, in order.
  struct Expansion {
    std::map<std::string, Val> outputs;
    std::map<std::string, std::string> unreadable;  // output formal -> why
    std::vector<int> nodes;
    std::vector<int> after;  // NOT nodes of negated outputs
    std::optional<iec::Recipe> recipe;
    std::string passthrough;  // MOVE
    bool failed = false;
  };
  std::map<const Elem*, Expansion> exp;
  std::vector<const Elem*> order;  // blocks in run sequence
  std::map<const Elem*, int> rank;  // place in `order`
  // Variable -> how many blocks of `order` have run when its assignment happens: a block at a
  // place below that reads the previous cycle's value.
  std::map<std::string, int> write_after;
  std::map<std::string, int> copy_of;           // variable -> the node that holds it between cycles
  std::map<int, std::vector<int>> copies_at;    // place -> those nodes, run there
  std::set<int> emitted_copies;
  // Where the nodes of each place begin in the chart's sequence, once emitted: a copy made later
  // (for an output read at the end) for a place already emitted goes in there.
  std::map<int, std::size_t> place_pos;
  int current = 0;                              // the place being built
  std::map<std::string, Val> var_cache;
  std::set<std::string> resolving;
  std::map<const Elem*, std::optional<DataType>> operand_cache;
  // Operands of two types, which IEC refuses: "IN1 is INT and IN2 is REAL", and the two types.
  struct Mismatch {
    std::string text;
    DataType a, b;
  };
  std::map<const Elem*, Mismatch> operand_mismatch;
  std::set<const Elem*> typing;
};

struct Importer {
  std::string_view xml;
  std::string path;
  const PlcopenImportOptions& opt;
  Diagnostics& d;
  plc::Project p;
  std::vector<std::unique_ptr<Chart>> charts;   // [0] the top chart
  std::vector<std::unique_ptr<Body>> bodies;
  std::map<std::string, Chart*> subchart_of;    // FB type -> its chart
  std::map<std::string, std::pair<Body*, const Elem*>> global_writer;
  std::set<const Pou*> unused_reported;  // POUs whose unused variables were said
  bool order_note = false;

  // An item that cannot be mapped: an error, or with --partial a warning and the item skipped.
  void problem(const SourceLoc& at, std::string msg) {
    if (opt.partial)
      d.warning(at, msg + " (skipped: --partial)");
    else
      d.error(at, std::move(msg));
  }

  const Var* global(std::string_view n) const {
    for (const auto& g : p.globals)
      if (g.name == n) return &g;
    return nullptr;
  }
  std::set<const Var*> unknown_type_reported;
  std::set<std::string> library_noted;
  // Whether an operand of block e reads a variable of a type the file declares nowhere.
  bool reads_undeclared_type(Body& b, const Elem* e) {
    for (const auto& pin : e->inputs) {
      if (pin.links.size() != 1) continue;
      const auto src = b.by_id.find(pin.links[0].ref);
      if (src == b.by_id.end() || src->second->kind != ElemKind::InVariable) continue;
      const Var* v = var_of(b, src->second->expression);
      if (v && v->derived && !p.pou(v->type) && !iec::is_standard(upper(v->type))) return true;
    }
    return false;
  }
  std::string global_list(const std::string& n) const {
    const auto it = p.global_list.find(n);
    return it == p.global_list.end() ? std::string() : it->second;
  }

  // A declared type as the chart holds it: TIME is REAL in s.
  std::optional<DataType> chart_type(const Var& v, bool* time) {
    *time = false;
    const std::string t = upper(v.type);
    if (t == "TIME") {
      *time = true;
      return DataType::REAL;
    }
    if (auto dt = parse_type(t)) return dt;
    return std::nullopt;
  }

  std::string type_problem(const Var& v) {
    const std::string declared = v.alias.empty() ? "" : fmt::format(" (its type {} is declared as {})", v.alias, v.type);
    if (v.array_or_struct)
      return fmt::format("variable '{}'{}: {} types have no equivalent in a chart", v.name, declared, v.type);
    return fmt::format("variable '{}'{}: type {} is not one fbchart has (BOOL, SINT, USINT, INT, UINT, DINT, UDINT, "
                       "BYTE, WORD, DWORD, REAL, LREAL, and TIME as REAL seconds)",
                       v.name, declared, v.type);
  }

  // ---- the variables a body sees ----
  const Var* var_of(const Body& b, const std::string& n) {
    if (const Var* v = b.pou->var(n)) {
      if (v->kind == VarKind::External)
        if (const Var* g = global(n)) return g;
      return v;
    }
    return global(n);
  }
  bool is_global(const Body& b, const std::string& n) {
    const Var* v = b.pou->var(n);
    return (!v || v->kind == VarKind::External) && global(n);
  }

  // ---- values ----
  Val literal_val(const std::string& text, const SourceLoc& at, bool* ok) {
    std::string why;
    const auto lit = iec::parse_literal(text, &why);
    if (!lit) {
      problem(at, fmt::format("'{}': {}", text, why));
      *ok = false;
      return {};
    }
    Val v;
    v.k = Val::K::Const;
    v.text = lit->text;
    v.type = lit->type;
    v.time = lit->time;
    v.integer = lit->integer;
    return v;
  }

  static constexpr int kEndOfCycle = 1 << 30;

  // The value a block at place `reader` reads from variable `expr`: what was assigned to it, or
  // where the assignment comes later in the cycle, the previous cycle's.
  // The value read through a copy of `base` (copy_node) taken at `place`; none if no block can hold it.
  Val through_copy(Body& b, const std::string& var, const Val& base, int place, const SourceLoc& at) {
    const int copy = copy_node(b, var, base, place, at);
    if (copy < 0) return {};
    Val out = base;
    out.k = Val::K::Node;
    out.node = copy;
    out.pin = base.type == DataType::BOOL ? "Q" : "Y";
    return out;
  }

  // held: the reader is an assignment (out := cnt), whose variable holds the value as of its place
  // in the cycle; a block that writes it later must not be read directly then (a chart's output
  // shows a slot as the cycle ends), but through a copy taken at that place.
  Val resolve_var(Body& b, const std::string& expr, const SourceLoc& at, int reader, bool held = false) {
    Val base = var_value(b, expr, at);
    const auto w = b.write_after.find(expr);
    if (base.k == Val::K::None || !is_identifier(expr) || w == b.write_after.end() || w->second <= reader) return base;
    const Var* v = var_of(b, expr);
    bool time = false;
    const auto t = v ? chart_type(*v, &time) : std::nullopt;
    if (!t) return base;
    const std::string init = initial_text(*v, *t, time);
    // Where a block output starts after reset: its connector's initial value.
    const auto output_start = [](Body& bb, const Val& out) {
      const Node& src = bb.chart->nodes[static_cast<std::size_t>(out.node)];
      double start = 0;
      if (src.bt)
        for (const auto& ps : src.bt->pins)
          if (ps.name == out.pin) start = ps.init;
      return start;
    };
    std::string why;
    const double init_value = fbc::parse_literal(init, *t, "", &why).value_or(0);
    // What the reader sees, and what it sees in the first cycle, before any assignment ran.
    Val seen = base;
    double start = 0;
    const int rank = base.k == Val::K::Node ? b.chart->nodes[static_cast<std::size_t>(base.node)].rank : -1;
    if (base.k == Val::K::Const) {
      // Assigned a constant later in the cycle (started := TRUE): read through a copy taken at the
      // assignment, which is 0 until it first runs.
      start = fbc::parse_literal(base.text, *t, "", &why).value_or(0);
      if (start != init_value) seen = through_copy(b, expr, base, w->second, at), start = 0;
    } else if (base.k == Val::K::Node && rank >= reader) {
      // Its block runs after the reader: reading that block is reading the previous cycle. Where
      // the variable starts elsewhere than the block's output (osc := NOT(osc), osc FALSE, NOT's Q
      // starting at 1), a copy taken where the assignment stands starts at 0 as the variable does;
      // at any other initial value a select reads the block from the second cycle on.
      start = output_start(b, base);
      if (start != init_value && init_value == 0 && !held) return through_copy(b, expr, base, w->second, at);
      if (start != init_value) return from_initial(b, expr, base, init, reader, at);
      // An assignment before its source block runs holds the previous cycle's value: a copy taken
      // at the assignment's place, which the block then overwrites only for later readers.
      if (held) seen = through_copy(b, fmt::format("{}@{}", expr, reader), base, reader, at);
    } else {
      // Its block ran before the reader, or it is assigned a parameter or an input (i2 := i3): a
      // copy taken where the assignment stands holds it over.
      seen = through_copy(b, expr, base, w->second, at);
    }
    if (seen.k == Val::K::None) return seen;
    if (start != init_value) return from_initial(b, expr, seen, init, reader, at);
    // An assignment (or an output) shows the variable as it is at the reader's place: a copy
    // taken there of what runs later.
    if (held && seen.k == Val::K::Node && b.chart->nodes[static_cast<std::size_t>(seen.node)].rank > reader)
      return through_copy(b, fmt::format("{}@{}", expr, reader), seen, reader, at);
    return seen;
  }

  // A variable with an initial value other than 0, read before it is assigned: the first cycle
  // reads the initial value, the later ones what `seen` holds. A select at the reader's place
  // switched by a flag that turns 1 at the end of the first cycle.
  Val from_initial(Body& b, const std::string& var, const Val& seen, const std::string& init, int reader,
                   const SourceLoc& at) {
    const std::string key = fmt::format("{}@{}#initial", var, reader);
    const DataType t = seen.type.value_or(DataType::REAL);
    const std::string type = t == DataType::BOOL ? "BSW" : iec::typed_block("NSW", t);
    if (type.empty()) {
      problem(at, fmt::format("variable '{}' ({}) starts at {} and is read before it is assigned; keeping a {} over "
                              "a cycle takes a block fbchart does not have",
                              var, type_name(t), init, type_name(t)));
      return {};
    }
    auto select_of = [&](int n) {
      Val out = seen;
      out.k = Val::K::Node, out.node = n, out.pin = t == DataType::BOOL ? "Q" : "Y";
      return out;
    };
    if (const auto it = b.copy_of.find(key); it != b.copy_of.end()) return select_of(it->second);
    const int saved = b.current;
    int started = -1;
    if (const auto it = b.copy_of.find("#started"); it != b.copy_of.end()) {
      started = it->second;
    } else {
      b.current = static_cast<int>(b.order.size());
      started = add_node(b, "BSW", b.prefix + "started", at);
      Node& flag = b.chart->nodes[static_cast<std::size_t>(started)];
      Val one;
      one.k = Val::K::Const, one.text = "true", one.type = DataType::BOOL;
      flag.pins = {{"I0", one}};
      flag.pin_locs = {at};
      flag.comment = "0 in the first cycle, 1 from the second: the variables read before they are assigned start at "
                     "their initial values";
      b.copy_of["#started"] = started;
      run_at(b, started, b.current);
    }
    b.current = reader;
    const int n = add_node(b, type, b.prefix + var + "_init", at);
    b.current = saved;
    Node& node = b.chart->nodes[static_cast<std::size_t>(n)];
    Val first, flag;
    first.k = Val::K::Const, first.text = init, first.type = t;
    flag.k = Val::K::Node, flag.node = started, flag.pin = "Q", flag.type = DataType::BOOL;
    node.pins = {{"I", flag}, {t == DataType::BOOL ? "I0" : "X0", first}, {t == DataType::BOOL ? "I1" : "X1", seen}};
    node.pin_locs = {at, at, at};
    node.comment = fmt::format("'{}' as it is before this cycle's assignment: {} in the first cycle, as declared", var, init);
    b.copy_of[key] = n;
    run_at(b, n, reader);
    return select_of(n);
  }

  // A select block with its switch at 0: Y is X0, bit for bit, run at place `place`.
  int copy_node(Body& b, const std::string& var, const Val& v, int place, const SourceLoc& at) {
    if (const auto it = b.copy_of.find(var); it != b.copy_of.end()) return it->second;
    std::string type = v.type == DataType::BOOL ? "BSW" : v.type == DataType::INT ? "NSW_I" : v.type == DataType::DINT ? "NSW_D"
                       : v.type == DataType::REAL ? "NSW" : "";
    if (type.empty()) {
      problem(at, fmt::format("variable '{}' ({}) is read before it is assigned from a block that ran earlier; "
                              "holding an {} over a cycle takes a block fbchart does not have",
                              var, v.type ? type_name(*v.type) : "?", v.type ? type_name(*v.type) : "?"));
      return -1;
    }
    const int saved = b.current;
    b.current = place;
    // var may carry its place ("cnt@0", a copy for one assignment): the block is named for the variable.
    const int n = add_node(b, type, b.prefix + var.substr(0, var.find('@')) + "_held", at);
    b.current = saved;
    Node& node = b.chart->nodes[static_cast<std::size_t>(n)];
    node.pins.push_back({type == "BSW" ? "I0" : "X0", v});
    node.pin_locs.push_back(at);
    node.comment = var.find('@') == std::string::npos
                       ? fmt::format("holds '{}' as assigned, for the blocks that read it earlier in the cycle", var)
                       : fmt::format("'{}' as it was before this cycle's assignment, where an assignment reads it "
                                     "before its block runs",
                                     var.substr(0, var.find('@')));
    b.copy_of[var] = n;
    run_at(b, n, place);
    return n;
  }

  // A node made for an assignment runs at that assignment's place in the body's sequence.
  void run_at(Body& b, int n, int place) {
    b.copies_at[place].push_back(n);
    if (const auto at_place = b.place_pos.find(place); at_place != b.place_pos.end()) {
      // Its place has run already: it goes where that place's nodes begin in the sequence.
      auto& seq = b.chart->sequence;
      seq.insert(seq.begin() + static_cast<std::ptrdiff_t>(at_place->second), n);
      b.emitted_copies.insert(n);
      for (auto it = std::next(at_place); it != b.place_pos.end(); ++it) ++it->second;
    }
  }

  void emit_copies(Body& b, int place) {
    const auto it = b.copies_at.find(place);
    if (it == b.copies_at.end()) return;
    for (const int n : it->second)
      if (b.emitted_copies.insert(n).second) b.chart->sequence.push_back(n);
  }

  // An enumeration's value named in an expression: TYPE#NAME, or NAME alone where no variable has
  // that name and one enumeration of the POU's variables or the file's types has it.
  std::optional<Val> enum_literal(const Body& b, const std::string& expr, const SourceLoc& at, bool quiet = false) {
    const auto hash = expr.find('#');
    const std::string type = hash == std::string::npos ? "" : upper(expr.substr(0, hash));
    const std::string name = upper(hash == std::string::npos ? expr : expr.substr(hash + 1));
    if (hash == std::string::npos && (!is_identifier(expr) || var_of(b, expr))) return std::nullopt;
    std::vector<std::pair<std::string, std::int64_t>> found;  // (enumeration, number)
    const auto look = [&](const std::string& enumeration, const std::vector<std::pair<std::string, std::int64_t>>& values) {
      if (!type.empty() && upper(enumeration) != type) return;
      for (const auto& [n, number] : values)
        if (upper(n) == name && std::none_of(found.begin(), found.end(), [&](const auto& f) { return upper(f.first) == upper(enumeration); }))
          found.emplace_back(enumeration, number);
    };
    for (const auto& [key, decl] : p.data_types)
      if (decl.base == "enum") look(decl.name, decl.values);
    for (const auto& v : b.pou->vars)
      if (v.enumeration == "(anonymous)") look(v.enumeration, v.enum_values);
    if (found.empty()) {
      if (!quiet && !type.empty() && p.data_types.count(type) && p.data_types.at(type).base == "enum")
        problem(at, fmt::format("'{}': enumeration {} has no value {}", expr, p.data_types.at(type).name, expr.substr(hash + 1)));
      return type.empty() || !p.data_types.count(type) ? std::nullopt : std::optional<Val>(Val{});
    }
    if (found.size() > 1) {
      if (!quiet) problem(at, fmt::format("'{}' is a value of enumerations {} and {}: say which ({}#{})", expr, found[0].first,
                              found[1].first, found[0].first, expr));
      return Val{};
    }
    Val v;
    v.k = Val::K::Const;
    v.text = std::to_string(found[0].second);
    v.type = DataType::INT;
    return v;
  }

  Val var_value(Body& b, const std::string& expr, const SourceLoc& at) {
    if (auto e = enum_literal(b, expr, at)) return *e;
    if (iec::looks_literal(expr)) {
      bool ok = true;
      return literal_val(expr, at, &ok);
    }
    if (const auto dot = expr.find('.'); dot != std::string::npos) {
      const std::string inst = expr.substr(0, dot), out = expr.substr(dot + 1);
      const auto it = b.instance_elem.find(inst);
      if (it == b.instance_elem.end()) {
        problem(at, fmt::format("'{}': no function block instance '{}' is called in this body", expr, inst));
        return {};
      }
      return output_of(b, it->second, out, at, kEndOfCycle);
    }
    if (!is_identifier(expr)) {
      problem(at, fmt::format("expression '{}': only a variable name or a literal can be mapped, not an "
                              "expression",
                              expr));
      return {};
    }
    if (const auto it = b.var_cache.find(expr); it != b.var_cache.end()) return it->second;
    if (b.resolving.count(expr)) {
      problem(at, fmt::format("variable '{}' is assigned from itself with no block in between", expr));
      return {};
    }
    const Var* v = var_of(b, expr);
    if (!v) {
      problem(at, fmt::format("'{}' is no variable of POU '{}' nor a global one", expr, b.pou->name));
      return {};
    }
    if (v->derived) {
      // A type declared nowhere was said at its declaration; an instance is no value.
      if (p.pou(v->type) || iec::is_standard(upper(v->type)))
        problem(at, fmt::format("'{}' is an instance of function block '{}', not a value: read one of its outputs "
                                "('{}.<output>')",
                                expr, v->type, expr));
      return {};
    }
    bool time = false;
    const auto t = chart_type(*v, &time);
    if (!t) {
      problem(v->loc, type_problem(*v));
      return {};
    }
    std::string key = (is_global(b, expr) ? "" : b.prefix) + (v->original.empty() ? expr : v->original);
    // Inside a sub-chart, a global is either the sub-chart's own parameter (fbchart says whose it
    // is) or the including chart's, which each instance binds.
    const bool sub = b.chart != charts[0].get() && is_global(b, expr);
    if (sub && !b.chart->instance.empty() && v->qualified.rfind(b.chart->instance + ".", 0) == 0 &&
        v->qualified.find('.', b.chart->instance.size() + 1) == std::string::npos)
      key = v->qualified.substr(b.chart->instance.size() + 1);
    else if (sub)
      b.chart->outer.push_back({global_list(expr) != "inputs", key});
    b.resolving.insert(expr);
    Val out;
    const std::string list = is_global(b, expr) ? global_list(expr) : std::string();
    // A written variable is a wire from its writer, in this body or (a global) in another.
    std::vector<std::pair<Body*, const Elem*>> ws;
    if (is_global(b, expr)) {
      if (const auto g = global_writer.find(expr); g != global_writer.end()) ws.push_back(g->second);
    } else {
      for (const Elem* w : b.writers[expr]) ws.push_back({&b, w});
    }
    if (v->kind == VarKind::Input && !ws.empty()) {
      problem(ws[0].second->loc, fmt::format("input variable '{}' is written in the body: an interface input cannot be", expr));
    } else if (v->kind == VarKind::InOut) {
      problem(v->loc, fmt::format("VAR_IN_OUT '{}': a chart interface has no in-out connector", expr));
    } else if (v->kind == VarKind::Input || list == "inputs" || v->address.rfind("%I", 0) == 0 ||
               (v->kind == VarKind::External && !global(expr) && ws.empty())) {
      if (v->kind == VarKind::External)
        d.warning(v->loc, fmt::format("external variable '{}' is declared by no configuration or resource of this file "
                                      "(an extension provides it): it becomes an interface input",
                                      expr));
      out.k = Val::K::Input;
      out.text = key;
      out.type = t;
      out.time = time;
      add_input(*b.chart, key, *v, *t, time);
    } else if (!ws.empty()) {
      if (ws.size() > 1 || (is_global(b, expr) && false)) {
        problem(ws[1].second->loc, fmt::format("variable '{}' is written in {} places; a wire has one writer", expr, ws.size()));
      } else {
        Body& wb = *ws[0].first;
        const Elem* w = ws[0].second;
        if (w->in.links.size() != 1) {
          problem(w->loc, fmt::format("assignment to '{}' has {} connections; it needs one", expr, w->in.links.size()));
        } else {
          const auto when = wb.write_after.find(expr);
          out = resolve_link(wb, w->in.links[0], when == wb.write_after.end() ? kEndOfCycle : when->second,
                             /*held=*/true);
          if (out.k == Val::K::Node && wb.chart != b.chart) {
            problem(at, fmt::format("'{}' is written inside function block '{}' and read outside it", expr, wb.pou->name));
            out = {};
          }
          // The variable's own declaration decides the type of what it carries.
          if (out.k == Val::K::Const) out.type = t, out.time = time, out.integer = false;
          if (out.k == Val::K::Node && out.type && *out.type != *t) {
            const std::string_view given = type_name(*out.type);
            const char* a = std::string_view("AEIOU").find(given.front()) != std::string_view::npos ? "an" : "a";
            problem(w->loc, fmt::format("'{}' is {} and is assigned {} {} ({}): IEC would need a conversion here, and "
                                        "fbchart's blocks compute this in {}; declare '{}' {}",
                                        expr, type_name(*t), a, given,
                                        wb.chart->nodes[static_cast<std::size_t>(out.node)].name, type_name(*out.type),
                                        expr, type_name(*out.type)));
            out = {};
          }
        }
      }
    } else if (v->kind == VarKind::Output) {
      problem(v->loc, fmt::format("output variable '{}' is read but never written", expr));
    } else {
      // Read, never written: a parameter with the declared initial value.
      out.k = Val::K::Param;
      out.text = key;
      out.type = t;
      out.time = time;
      add_param(*b.chart, key, *v, *t, time);
    }
    b.resolving.erase(expr);
    // A value declared in s or ms (fbchart's units of time) is a time as much as a TIME is.
    if ((v->unit == "s" || v->unit == "ms") && (out.k == Val::K::Param || out.k == Val::K::Input)) out.time = true;
    b.var_cache[expr] = out;
    return out;
  }

  std::string initial_text(const Var& v, DataType t, bool time) {
    // IEC: a subrange starts at its lower limit, an enumeration at its first value, unless told.
    if (v.initial.empty() && !v.range_lower.empty()) return v.range_lower;
    if (v.initial.empty() && !v.enum_values.empty()) return std::to_string(v.enum_values.front().second);
    if (v.initial.empty()) return t == DataType::BOOL ? "false" : "0";
    if (!v.enum_values.empty()) {
      const std::string name = upper(v.initial.substr(v.initial.find('#') == std::string::npos ? 0 : v.initial.find('#') + 1));
      for (const auto& [n, number] : v.enum_values)
        if (upper(n) == name) return std::to_string(number);
      problem(v.loc, fmt::format("variable '{}': initial value '{}' is no value of enumeration {}", v.name, v.initial,
                                 v.enumeration));
      return "0";
    }
    std::string why;
    const auto lit = iec::parse_literal(v.initial, &why);
    if (!lit) {
      problem(v.loc, fmt::format("variable '{}': initial value '{}': {}", v.name, v.initial, why));
      return "0";
    }
    if (time != lit->time) {
      problem(v.loc, fmt::format("variable '{}': initial value '{}' is {} a duration, the variable {}", v.name,
                                 v.initial, lit->time ? "" : "not", time ? "is a TIME" : "is not"));
      return "0";
    }
    std::string w;
    if (!fbc::parse_literal(lit->text, t, "", &w)) {
      problem(v.loc, fmt::format("variable '{}': initial value '{}' does not fit {}: {}", v.name, v.initial,
                                 type_name(t), w));
      return "0";
    }
    return lit->text;
  }

  void add_param(Chart& c, const std::string& name, const Var& v, DataType t, bool time) {
    for (const auto& q : c.params)
      if (q.name == name) return;
    c.names.insert(name);
    c.params.push_back({name, t, initial_text(v, t, time), time ? "s" : v.unit, v.doc, v.loc});
  }
  void add_input(Chart& c, const std::string& name, const Var& v, DataType t, bool time) {
    for (const auto& q : c.inputs)
      if (q.name == name) return;
    c.names.insert(name);
    Signal s{name, t, time ? "s" : v.unit, v.doc, v.bico, initial_text(v, t, time), {}, v.loc};
    c.inputs.push_back(std::move(s));
  }

  // The value on a connection: a block's output, a variable, a connector's.
  Val resolve_link(Body& b, const plc::Link& l, int reader, bool held = false) {
    const auto it = b.by_id.find(l.ref);
    if (it == b.by_id.end()) {
      problem(l.loc, fmt::format("refLocalId {} names no element of POU '{}'", l.ref, b.pou->name));
      return {};
    }
    const Elem* e = it->second;
    switch (e->kind) {
      case ElemKind::Block: return output_of(b, e, l.formal, l.loc, reader);
      case ElemKind::InVariable:
        if (e->negated) {
          problem(e->loc, fmt::format("negated inVariable '{}': negate the block input instead", e->expression));
          return {};
        }
        return resolve_var(b, e->expression, e->loc, reader, held);
      case ElemKind::InOutVariable:
        if (e->in.links.size() == 1) return resolve_link(b, e->in.links[0], reader, held);
        return resolve_var(b, e->expression, e->loc, reader, held);
      case ElemKind::Connector:  // CODESYS's CFC wires through connectors readers name directly
        if (e->in.links.size() == 1) return resolve_link(b, e->in.links[0], reader, held);
        problem(e->loc, fmt::format("connector '{}' needs one connection", e->name));
        return {};
      case ElemKind::Continuation: {
        const auto c = b.connectors.find(e->name);
        if (c == b.connectors.end()) {
          problem(e->loc, fmt::format("continuation '{}' has no connector of that name", e->name));
          return {};
        }
        if (c->second->in.links.size() != 1) {
          problem(c->second->loc, fmt::format("connector '{}' needs one connection", e->name));
          return {};
        }
        return resolve_link(b, c->second->in.links[0], reader, held);
      }
      default:
        problem(l.loc, fmt::format("a connection reads <{}> (localId {}), which gives no value", e->tag, l.ref));
        return {};
    }
  }

  Val output_of(Body& b, const Elem* e, const std::string& formal, const SourceLoc& at, int reader) {
    auto& x = b.exp[e];
    if (x.failed) return {};
    if (!x.passthrough.empty()) {
      for (const auto& pin : e->inputs)
        if (upper(pin.formal) == x.passthrough && pin.links.size() == 1) return resolve_link(b, pin.links[0], reader);
      problem(e->loc, "MOVE: its input IN is not connected");
      return {};
    }
    std::string f = upper(formal);
    if (f.empty() && x.outputs.size() == 1) f = x.outputs.begin()->first;
    // CODESYS names an operator's output Out1 (or "" in CFC, or after the function).
    if (f.empty() || ((f == upper(e->type_name) || f == "OUT1") && x.outputs.count("OUT") && !x.outputs.count(f))) f = "OUT";
    const auto it = x.outputs.find(f);
    if (it == x.outputs.end()) {
      if (const auto u = x.unreadable.find(f); u != x.unreadable.end())
        problem(at, fmt::format("{}.{} is read: {}", e->instance.empty() ? e->type_name : e->instance, f, u->second));
      else
        problem(at, fmt::format("{} has no output '{}'", e->instance.empty() ? e->type_name : e->instance, formal));
      return {};
    }
    return it->second;
  }

  // ---- types, before anything is built: a generic function's operands decide its block ----
  // untyped_literal: set when the value is a literal written without a type (1.5, 10), which takes
  // the type of the other operands.
  std::optional<DataType> link_type(Body& b, const plc::Link& l, bool* integer_literal, bool* untyped_literal = nullptr) {
    const auto it = b.by_id.find(l.ref);
    if (it == b.by_id.end()) return std::nullopt;
    const Elem* e = it->second;
    if (e->kind == ElemKind::InVariable || (e->kind == ElemKind::InOutVariable && e->in.links.empty())) {
      const std::string& ex = e->expression;
      if (const auto en = enum_literal(b, ex, e->loc, /*quiet=*/true)) return en->type;
      if (iec::looks_literal(ex)) {
        const auto lit = iec::parse_literal(ex, nullptr);
        if (lit && lit->integer) *integer_literal = true;
        if (untyped_literal) *untyped_literal = ex.find('#') == std::string::npos;
        return lit ? lit->type : std::nullopt;
      }
      if (const auto dot = ex.find('.'); dot != std::string::npos) {
        const auto inst = b.instance_elem.find(ex.substr(0, dot));
        if (inst == b.instance_elem.end()) return std::nullopt;
        return output_type(b, inst->second, ex.substr(dot + 1));
      }
      const Var* v = var_of(b, ex);
      bool time = false;
      return v ? chart_type(*v, &time) : std::nullopt;
    }
    // An in-out variable passes on its variable's value: the declared type decides (following its
    // link would go round a loop, acc := ADD(acc, 1), and take the literal's INT for a DINT).
    if (e->kind == ElemKind::InOutVariable && is_identifier(e->expression))
      if (const Var* v = var_of(b, e->expression)) {
        bool time = false;
        if (const auto t = chart_type(*v, &time)) return t;
      }
    if ((e->kind == ElemKind::InOutVariable || e->kind == ElemKind::Connector) && e->in.links.size() == 1)
      return link_type(b, e->in.links[0], integer_literal, untyped_literal);
    if (e->kind == ElemKind::Continuation) {
      const auto c = b.connectors.find(e->name);
      if (c == b.connectors.end() || c->second->in.links.size() != 1) return std::nullopt;
      return link_type(b, c->second->in.links[0], integer_literal, untyped_literal);
    }
    if (e->kind == ElemKind::Block) return output_type(b, e, l.formal);
    return std::nullopt;
  }

  std::optional<DataType> output_type(Body& b, const Elem* e, const std::string& formal) {
    const std::string t = upper(e->type_name), f = upper(formal);
    if (const Pou* fb = p.pou(e->type_name); fb && !iec::is_standard(t)) {
      for (const auto& v : fb->vars)
        if (upper(v.name) == f && v.kind == VarKind::Output) {
          bool time = false;
          return chart_type(v, &time);
        }
      return std::nullopt;
    }
    if (iec::is_function_block(t)) return f == "CV" ? DataType::INT : DataType::BOOL;  // a counter's CV; Q, Q1
    return iec::result_type(t, operand_type(b, e));
  }

  // The declared type of a variable that block e's output is assigned to, if one is.
  std::optional<DataType> assigned_type(Body& b, const Elem* e) {
    for (const Elem& w : b.pou->elems)
      if ((w.kind == ElemKind::OutVariable || w.kind == ElemKind::InOutVariable) && w.in.links.size() == 1 &&
          w.in.links[0].ref == e->id && is_identifier(w.expression))
        if (const Var* v = var_of(b, w.expression)) {
          bool time = false;
          if (const auto t = chart_type(*v, &time); t && is_arith_integer(*t)) return t;
        }
    return std::nullopt;
  }

  std::optional<DataType> operand_type(Body& b, const Elem* e) {
    if (const auto it = b.operand_cache.find(e); it != b.operand_cache.end()) return it->second;
    if (b.typing.count(e)) return std::nullopt;  // a loop: the other operands decide
    b.typing.insert(e);
    std::optional<DataType> t;
    bool integer = false;
    const std::string name = upper(e->type_name);
    const plc::Point *first_typed = nullptr, *real_literal = nullptr;
    std::optional<DataType> first_type;
    for (const auto& pin : e->inputs) {
      if (!iec::is_operand(name, upper(pin.formal)) || pin.links.size() != 1) continue;
      bool lit_int = false, untyped = false;
      const auto pt = link_type(b, pin.links[0], &lit_int, &untyped);
      integer = integer || lit_int;
      if (pt && !t) t = pt;
      // 0.5: a REAL or an LREAL (TRUE and FALSE are untyped too, but BOOL)
      if (pt && untyped && !lit_int && *pt != DataType::BOOL && !real_literal) real_literal = &pin;
      // Two operands of their own types that differ: IEC has no such call (ADD of INT and REAL).
      if (pt && !untyped && !iec::is_function_block(name)) {
        if (!first_typed) {
          first_typed = &pin;
          first_type = pt;
        } else if (*pt != *first_type && !b.operand_mismatch.count(e)) {
          b.operand_mismatch[e] = {fmt::format("{} is {} and {} is {}", first_typed->formal, type_name(*first_type),
                                               pin.formal, type_name(*pt)),
                                   *first_type, *pt};
        }
      }
    }
    if (first_typed && real_literal && !b.operand_mismatch.count(e) &&
        (*first_type == DataType::INT || *first_type == DataType::DINT || *first_type == DataType::BOOL))
      b.operand_mismatch[e] = {fmt::format("{} is {} and {} is a REAL literal", first_typed->formal,
                                           type_name(*first_type), real_literal->formal),
                               *first_type, DataType::REAL};
    // Whole-number literals only (IEC's ANY_INT): the type of the variable the result is assigned
    // to, as Beremiz's generator types it from the connection, else INT.
    if (!t && integer) t = assigned_type(b, e).value_or(DataType::INT);
    b.typing.erase(e);
    b.operand_cache[e] = t;
    return t;
  }

  // ---- building ----
  int add_node(Body& b, std::string type, const std::string& name, const SourceLoc& at) {
    Node n;
    n.type = std::move(type);
    n.name = b.chart->unique(name);
    n.group = b.group;
    n.loc = at;
    n.bt = BlockRegistry::global().find(n.type);
    n.rank = b.current;
    b.chart->nodes.push_back(std::move(n));
    return static_cast<int>(b.chart->nodes.size() - 1);
  }

  std::string node_base(const Body& b, const Elem* e) {
    if (!e->instance.empty()) {
      const Var* v = b.pou->var(e->instance);
      return b.prefix + (v && !v->original.empty() ? v->original : e->instance);
    }
    return b.prefix + fmt::format("{}_{}", e->type_name, e->id);
  }

  // Phase 1: every block's nodes and output values, so a later block can be read (feedback).
  void expand(Body& b, const Elem* e) {
    auto& x = b.exp[e];
    const std::string t = upper(e->type_name);
    const std::string base = node_base(b, e);
    if (!is_identifier(base)) {
      problem(e->loc, fmt::format("block name '{}' is not an identifier", base));
      x.failed = true;
      return;
    }
    // A DCC block type declared as a function block (as fbchart's export writes it): that block.
    if (const Pou* fb = p.pou(e->type_name); fb && !fb->dcc_type.empty()) {
      const BlockType* bt = BlockRegistry::global().find(fb->dcc_type);
      if (!bt) {
        problem(fb->loc, fmt::format("function block '{}' declares DCC block type '{}', which fbchart does not have",
                                     fb->name, fb->dcc_type));
        x.failed = true;
        return;
      }
      iec::Recipe r;
      r.blocks.push_back({std::string(bt->name), "", {}});
      // fbchart's export writes a connector IEC reserves with "_v" (PIC's EN as EN_v).
      const auto formal = [](std::string_view n) { return upper(iec::safe_name(n)); };
      for (const auto& ps : bt->pins)
        if (ps.dir == PinDir::In)
          r.blocks[0].pins.push_back({std::string(ps.name), iec::Arg{iec::Arg::Kind::Iec, formal(ps.name), -1, {}, false, {}}});
        else
          r.outputs.push_back({formal(ps.name), {0, std::string(ps.name)}});
      x.nodes.push_back(add_node(b, std::string(bt->name), base, e->loc));
      for (const auto& [iec_output, where] : r.outputs) {
        Val o;
        o.k = Val::K::Node;
        o.node = x.nodes[0];
        o.pin = where.second;
        for (const auto& ps : bt->pins)
          if (ps.name == o.pin) o.type = ps.type;
        x.outputs[iec_output] = o;
      }
      x.recipe = std::move(r);
      return;
    }
    // A user function block with an FBD body: a sub-chart.
    if (const Pou* fb = p.pou(e->type_name); fb && !iec::is_standard(t)) {
      if (fb->kind == plc::PouKind::Function) {
        problem(e->loc, fmt::format("user function '{}': only function blocks become sub-charts; make it a function block",
                                    fb->name));
        x.failed = true;
        return;
      }
      Chart* sub = subchart(*fb, b);
      if (!sub) {
        x.failed = true;
        return;
      }
      bind_outer(b, *sub, e->loc);
      if (e->instance.empty()) {
        problem(e->loc, fmt::format("call of function block '{}' with no instance name", fb->name));
        x.failed = true;
        return;
      }
      Node n;
      n.file = sub->file;
      n.name = b.chart->unique(base);
      n.group = b.group;
      n.loc = e->loc;
      n.fb = fb;
      n.rank = b.current;
      for (const auto& [param, name] : sub->outer)
        if (param) {
          n.bound_params.push_back(name);
        } else {
          Val in;
          in.k = Val::K::Input;
          in.text = name;
          n.pins.push_back({name, in});
          n.pin_locs.push_back(e->loc);
        }
      b.chart->nodes.push_back(std::move(n));
      const int id = static_cast<int>(b.chart->nodes.size() - 1);
      x.nodes.push_back(id);
      for (const auto& v : fb->vars)
        if (v.kind == VarKind::Output) {
          bool time = false;
          Val o;
          o.k = Val::K::Node;
          o.node = id;
          o.pin = v.name;
          o.type = chart_type(v, &time);
          o.time = time;
          x.outputs[upper(v.name)] = o;
        }
      return;
    }
    if (!iec::is_standard(t)) {
      std::string pins;
      for (const auto& i : e->inputs) pins += (pins.empty() ? "" : ", ") + i.formal;
      std::string outs;
      for (const auto& o : e->outputs) outs += (outs.empty() ? "" : ", ") + o.formal;
      problem(e->loc, fmt::format("block type '{}' ({}): neither an IEC standard function nor a function block of "
                                  "this file; inputs {}, outputs {}. docs/porting.md lists what is mapped",
                                  e->type_name, e->instance.empty() ? "a function" : "instance " + e->instance,
                                  pins.empty() ? "none" : pins, outs.empty() ? "none" : outs));
      x.failed = true;
      return;
    }
    std::vector<std::string> formals;
    for (const auto& pin : e->inputs) {
      const std::string f = upper(pin.formal);
      if (f == "EN") continue;
      formals.push_back(f);
    }
    std::string why;
    const auto operand = operand_type(b, e);
    if (const auto m = b.operand_mismatch.find(e); m != b.operand_mismatch.end()) {
      problem(e->loc, fmt::format("{}{}: {}; IEC's {} takes its inputs in one type: convert one first ({}_TO_{} or "
                                  "{}_TO_{})",
                                  e->type_name, e->instance.empty() ? "" : " " + e->instance, m->second.text, t,
                                  type_name(m->second.a), type_name(m->second.b), type_name(m->second.b),
                                  type_name(m->second.a)));
      x.failed = true;
      return;
    }
    auto r = iec::recipe(t, operand, formals, &why);
    if (!r && !operand && reads_undeclared_type(b, e)) {  // said once, at the variable's declaration
      x.failed = true;
      return;
    }
    if (!r && !operand) {
      // Say what the operands are, so the user sees which type fbchart lacks.
      std::string what;
      for (const auto& pin : e->inputs) {
        if (!iec::is_operand(t, upper(pin.formal)) || pin.links.size() != 1) continue;
        const auto src = b.by_id.find(pin.links[0].ref);
        if (src == b.by_id.end()) continue;
        std::string desc = src->second->kind == ElemKind::Block ? fmt::format("{} output {}", src->second->type_name, pin.links[0].formal)
                                                                : fmt::format("'{}'", src->second->expression);
        if (src->second->kind == ElemKind::InVariable)
          if (const Var* v = var_of(b, src->second->expression)) desc += fmt::format(" ({})", v->type);
        what += fmt::format("{}{} reads {}", what.empty() ? "" : ", ", pin.formal, desc);
      }
      if (!what.empty()) why += fmt::format("; {}", what);
    }
    if (!r) {
      problem(e->loc, fmt::format("{}{}: {}", e->type_name, e->instance.empty() ? "" : " " + e->instance, why));
      x.failed = true;
      return;
    }
    if (!r->passthrough.empty()) {
      x.passthrough = r->passthrough;
      return;
    }
    for (const auto& rb : r->blocks) {
      std::string type = rb.type;
      if (t == "MUX" && type == "NCM_I") {
        // The comparators take K's type.
        for (const auto& pin : e->inputs)
          if (upper(pin.formal) == "K" && pin.links.size() == 1) {
            bool li = false;
            if (link_type(b, pin.links[0], &li) == DataType::DINT) type = "NCM_D";
          }
      }
      x.nodes.push_back(add_node(b, type, rb.role.empty() ? base : base + "_" + rb.role, e->loc));
    }
    for (const auto& [formal, where] : r->outputs) {
      Val o;
      o.k = Val::K::Node;
      o.node = x.nodes[static_cast<std::size_t>(where.first)];
      o.pin = where.second;
      const Node& n = b.chart->nodes[static_cast<std::size_t>(o.node)];
      if (n.bt)
        for (const auto& ps : n.bt->pins)
          if (ps.name == o.pin) o.type = ps.type;
      x.outputs[formal] = o;
    }
    for (const auto& [formal, reason] : r->unmapped_outputs) x.unreadable[formal] = reason;
    // A negated output: a NOT right after the block, which every reader of that output reads.
    for (const auto& op : e->outputs) {
      const std::string f = upper(op.formal) == upper(e->type_name) ? "OUT" : upper(op.formal);
      if (f == "ENO") continue;
      if (!op.negated) continue;
      auto it = x.outputs.find(f);
      if (it == x.outputs.end()) continue;
      if (it->second.type != DataType::BOOL) {
        problem(op.loc, fmt::format("{}.{}: only a BOOL output can be negated", base, op.formal));
        continue;
      }
      const int nn = add_node(b, "NOT", base + "_not" + f, op.loc);
      b.chart->nodes[static_cast<std::size_t>(nn)].pins.push_back({"I", it->second});
      b.chart->nodes[static_cast<std::size_t>(nn)].pin_locs.push_back(op.loc);
      x.after.push_back(nn);
      Val nv;
      nv.k = Val::K::Node;
      nv.node = nn;
      nv.pin = "Q";
      nv.type = DataType::BOOL;
      it->second = nv;
    }
    x.recipe = std::move(r);
  }

  // A value that has to pass an inserted node first (negation, edge): that node runs before `before`.
  Val through(Body& b, const std::string& type, const std::string& name, Val v, const SourceLoc& at,
              std::vector<std::pair<std::string, Val>> extra = {}) {
    const int n = add_node(b, type, name, at);
    Node& node = b.chart->nodes[static_cast<std::size_t>(n)];
    node.pins.push_back({node.bt && !node.bt->pins.empty() && node.bt->pins[0].name == "I1" ? "I1" : "I", std::move(v)});
    node.pin_locs.push_back(at);
    for (auto& e : extra) node.pins.push_back(std::move(e)), node.pin_locs.push_back(at);
    b.chart->sequence.push_back(n);
    Val out;
    out.k = Val::K::Node;
    out.node = n;
    out.pin = "Q";
    out.type = DataType::BOOL;
    return out;
  }

  // matiec's TON and TOF time on the task's clock, which moves once a cycle: at PT = 0 TON's Q
  // comes a cycle after IN rises and TOF's Q falls a cycle after IN (lib/timer.txt), as PDE and PDF
  // count any T above 0 up to one sampling time. So PT = 0 (or none) becomes T = 1 µs.
  void timer_at_zero(const Elem* e, const std::string& base, std::map<std::string, std::pair<Val, SourceLoc>>& in) {
    const std::string t = upper(e->type_name);
    if ((t != "TON" && t != "TOF") || p.pou(e->type_name)) return;
    const auto pt = in.find("PT");
    if (pt == in.end() || (pt->second.first.k == Val::K::Const && std::stod(pt->second.first.text) == 0)) {
      Val tick;
      tick.k = Val::K::Const, tick.text = "0.001ms", tick.type = DataType::REAL, tick.time = true;
      in["PT"] = {tick, pt == in.end() ? e->loc : pt->second.second};
    } else if (pt->second.first.k != Val::K::Const) {
      d.warning(pt->second.second, fmt::format("{}.PT: where it is 0 at run time, matiec's {} takes one cycle and {} "
                                               "none; give it at least one sampling time",
                                               base, t, t == "TON" ? "PDE" : "PDF"));
    }
  }

  // Phase 2: in run sequence, each block's connectors.
  void emit(Body& b, const Elem* e) {
    auto& x = b.exp[e];
    if (x.failed || !x.passthrough.empty()) return;
    const std::string base = node_base(b, e);
    std::map<std::string, std::pair<Val, SourceLoc>> in;  // IEC formal -> value
    for (const auto& pin : e->inputs) {
      const std::string f = upper(pin.formal);
      if (pin.links.empty()) continue;
      if (pin.links.size() > 1) {
        problem(pin.loc, fmt::format("{}.{}: {} connections on one input", base, pin.formal, pin.links.size()));
        continue;
      }
      Val v = resolve_link(b, pin.links[0], b.current);
      if (v.k == Val::K::None) {
        // Its source was skipped (--partial): the input computes from its default from now on.
        if (opt.partial)
          d.warning(pin.loc, fmt::format("{}.{}: what feeds it was skipped, so it keeps its default and the block "
                                         "computes with that",
                                         base, pin.formal));
        continue;
      }
      // fbchart's export passes a DCC type's body its group's sampling time (TA_MS): in a chart the
      // group gives it.
      if (f == "TA_MS")
        if (const Pou* fb = p.pou(e->type_name); fb && !fb->dcc_type.empty()) continue;
      if (f == "EN") {
        if (!(v.k == Val::K::Const && v.text == "true"))
          problem(pin.loc, fmt::format("{}.EN: a block that runs only when enabled has no equivalent; connect EN "
                                       "to TRUE or remove it",
                                       base));
        continue;
      }
      if (pin.negated || !pin.edge.empty()) {
        if (v.type != DataType::BOOL) {
          problem(pin.loc, fmt::format("{}.{}: only a BOOL input can be negated or edge-triggered", base, pin.formal));
          continue;
        }
        if (pin.negated) {
          if (v.k == Val::K::Const)
            v.text = v.text == "true" ? "false" : "true";
          else
            v = through(b, "NOT", base + "_not" + f, v, pin.loc);
        }
        if (pin.edge == "rising") {
          Val t0;
          t0.k = Val::K::Const;
          t0.text = "0";
          v = through(b, "MFP", base + "_rise" + f, v, pin.loc, {{"T", t0}});
        } else if (pin.edge == "falling") {
          problem(pin.loc, fmt::format("{}.{}: a falling-edge input; use an F_TRIG block", base, pin.formal));
          continue;
        }
      }
      in[f] = {v, pin.loc};
    }
    timer_at_zero(e, base, in);
    // CODESYS's Standard library names the counters' reset and load RESET and LOAD, IEC's R and LD
    // (helpme-codesys.com, Standard, Counter: CTU, CTD, CTUD).
    if (const std::string t = upper(e->type_name); (t == "CTU" || t == "CTD" || t == "CTUD") && !p.pou(e->type_name))
      for (const auto& [codesys, iec_name] : {std::pair{"RESET", "R"}, std::pair{"LOAD", "LD"}})
        if (const auto it = in.find(codesys); it != in.end() && !in.count(iec_name)) {
          in[iec_name] = it->second;
          in.erase(it);
        }
    for (const auto& pin : e->inouts)
      if (!pin.links.empty()) problem(pin.loc, fmt::format("{}.{}: VAR_IN_OUT connectors have no equivalent", base, pin.formal));

    if (x.nodes.size() == 1 && !x.recipe && b.chart->nodes[static_cast<std::size_t>(x.nodes[0])].fb) {
      // A sub-chart instance: its inputs by name.
      Node& n = b.chart->nodes[static_cast<std::size_t>(x.nodes[0])];
      for (auto& [f, vl] : in) {
        std::string name;
        for (const auto& v : n.fb->vars)
          if (upper(v.name) == f && v.kind == VarKind::Input) name = v.name;
        if (name.empty()) {
          problem(vl.second, fmt::format("{}: function block {} has no input '{}'", base, n.fb->name, f));
          continue;
        }
        n.pins.push_back({name, vl.first});
        n.pin_locs.push_back(vl.second);
      }
      b.chart->sequence.push_back(x.nodes[0]);
      return;
    }
    const iec::Recipe& r = *x.recipe;
    std::set<std::string> used;
    for (std::size_t k = 0; k < r.blocks.size(); ++k) {
      Node& n = b.chart->nodes[static_cast<std::size_t>(x.nodes[k])];
      for (const auto& [pin, arg] : r.blocks[k].pins) {
        Val v;
        SourceLoc at = e->loc;
        if (arg.kind == iec::Arg::Kind::Iec) {
          const auto it = in.find(arg.iec);
          used.insert(arg.iec);
          if (it == in.end()) continue;  // open: the connector's default
          v = it->second.first;
          at = it->second.second;
        } else if (arg.kind == iec::Arg::Kind::Node) {
          v.k = Val::K::Node;
          v.node = x.nodes[static_cast<std::size_t>(arg.node)];
          v.pin = arg.pin;
          v.feedback = arg.feedback;
        } else {
          v.k = Val::K::Const;
          v.text = arg.value;
        }
        n.pins.push_back({pin, v});
        n.pin_locs.push_back(at);
      }
      b.chart->sequence.push_back(x.nodes[k]);
    }
    for (const auto& [f, vl] : in)
      if (!used.count(f))
        problem(vl.second, fmt::format("{}: {} has no input '{}' fbchart maps", base, e->type_name, f));
    // What the block's IEC semantics need that a free block does not check itself.
    const std::string t = upper(e->type_name);
    if (t == "LIMIT") {
      const auto mn = in.find("MN"), mx = in.find("MX");
      if (mn != in.end() && mx != in.end() && mn->second.first.k == Val::K::Const && mx->second.first.k == Val::K::Const &&
          std::stod(mn->second.first.text) > std::stod(mx->second.first.text))
        problem(e->loc, fmt::format("{}: MN > MX; IEC's LIMIT gives MN there, LIM gives MX", base));
    }
    if (t == "TP") {
      const auto pt = in.find("PT");
      if (pt == in.end() || (pt->second.first.k == Val::K::Const && std::stod(pt->second.first.text) == 0))
        problem(e->loc, fmt::format("{}: PT = 0; IEC's TP gives no pulse, MFP one of one cycle", base));
    }
    for (const int nn : x.after) b.chart->sequence.push_back(nn);
  }

  void expand_all(Body& b) {
    for (std::size_t j = 0; j < b.order.size(); ++j) {
      if (b.order[j]->kind != ElemKind::Block) continue;  // an assignment's place
      b.current = static_cast<int>(j);
      expand(b, b.order[j]);
      // A block's documentation is the comment of the block it becomes (the first, where it takes several).
      const Elem* e = b.order[j];
      if (const auto& x = b.exp[e]; !e->doc.empty() && !x.nodes.empty()) {
        Node& n = b.chart->nodes[static_cast<std::size_t>(x.nodes[0])];
        if (n.comment.empty()) n.comment = e->doc;
      }
    }
  }
  void emit_all(Body& b) {
    for (std::size_t j = 0; j < b.order.size(); ++j) {
      b.current = static_cast<int>(j);
      b.place_pos[static_cast<int>(j)] = b.chart->sequence.size();
      if (b.order[j]->kind == ElemKind::Block) emit(b, b.order[j]);
      emit_copies(b, static_cast<int>(j) + 1);
    }
    b.current = static_cast<int>(b.order.size());
  }
  void build(Body& b) {
    expand_all(b);
    emit_all(b);
    finish_outputs(b);
    end_of_cycle(b);
  }
  // What the outputs' reads placed at the end of the cycle, after all else.
  void end_of_cycle(Body& b) { emit_copies(b, static_cast<int>(b.order.size())); }

  // What a sub-chart reads from the including chart, made there too (and passed further up).
  void bind_outer(Body& b, const Chart& sub, const SourceLoc& at) {
    for (const auto& [param, name] : sub.outer) {
      const Var* g = global(name);
      for (const auto& x : p.globals)
        if (x.original == name) g = &x;
      if (!g) {
        problem(at, fmt::format("sub-chart {} reads '{}', which no global declares", sub.name, name));
        continue;
      }
      bool time = false;
      const auto t = chart_type(*g, &time);
      if (!t) continue;
      if (param)
        add_param(*b.chart, name, *g, *t, time);
      else
        add_input(*b.chart, name, *g, *t, time);
      if (b.chart != charts[0].get() &&
          std::find(b.chart->outer.begin(), b.chart->outer.end(), std::make_pair(param, name)) == b.chart->outer.end())
        b.chart->outer.push_back({param, name});
    }
  }

  // A function block type's sub-chart, built once.
  Chart* subchart(const Pou& fb, const Body& from) {
    if (const auto it = subchart_of.find(fb.name); it != subchart_of.end()) return it->second;
    if (fb.body != "FBD") {
      problem(fb.body_loc.file ? fb.body_loc : fb.loc,
              fmt::format("function block '{}' has {} body; only FBD bodies can be imported",
                          fb.name, fb.body.empty() ? "no" : "an " + fb.body));
      subchart_of[fb.name] = nullptr;
      return nullptr;
    }
    if (!is_identifier(fb.name)) {
      problem(fb.loc, fmt::format("function block name '{}' is not an identifier", fb.name));
      return nullptr;
    }
    auto c = std::make_unique<Chart>();
    c->name = fb.name;
    c->file = fb.name + ".xml";
    c->instance = fb.instance;
    // fbchart's own export: the sub-chart's parameters in the order the chart had them, read or not.
    if (!fb.instance.empty())
      for (const auto& g : p.globals)
        if (global_list(g.name) == "parameters" && g.qualified.rfind(fb.instance + ".", 0) == 0 &&
            g.qualified.find('.', fb.instance.size() + 1) == std::string::npos) {
          bool time = false;
          if (const auto t = chart_type(g, &time)) add_param(*c, g.qualified.substr(fb.instance.size() + 1), g, *t, time);
        }
    c->doc = fb.doc;
    c->base_clock = charts[0]->base_clock;
    const Group& g = group_of(from.group);
    c->groups.push_back({1, g.sampling, fmt::format("the sampling of the task that first calls {}; an instance's "
                                                    "group= sets the one it runs in",
                                                    fb.name),
                         fb.loc});
    Chart* raw = c.get();
    charts.push_back(std::move(c));
    subchart_of[fb.name] = raw;
    auto body = std::make_unique<Body>();
    body->pou = &fb;
    body->chart = raw;
    body->group = 1;
    Body* bb = body.get();
    bodies.push_back(std::move(body));
    prepare(*bb);
    build(*bb);
    return raw;
  }

  const Group& group_of(int number) const {
    for (const auto& g : charts[0]->groups)
      if (g.number == number) return g;
    return charts[0]->groups.front();
  }

  // Indexes a body and decides its run sequence.
  void prepare(Body& b) {
    const Pou& pou = *b.pou;
    for (const Elem& e : pou.elems) {
      if (!e.id.empty()) b.by_id[e.id] = &e;
      if (e.kind == ElemKind::Connector) b.connectors[e.name] = &e;
      if ((e.kind == ElemKind::OutVariable || e.kind == ElemKind::InOutVariable) && !e.in.links.empty()) {
        // An assignment to a name nothing declares would be lost: refused as a read of one is.
        if (is_identifier(e.expression) && !var_of(b, e.expression))
          problem(e.loc, fmt::format("<{}> assigns '{}', which is no variable of POU '{}' nor a global one; declare "
                                     "it",
                                     e.tag, e.expression, b.pou->name));
        b.writers[e.expression].push_back(&e);
        if (is_global(b, e.expression)) {
          if (global_writer.count(e.expression))
            problem(e.loc, fmt::format("global '{}' is written by more than one program", e.expression));
          else
            global_writer[e.expression] = {&b, &e};
        }
      }
      if (e.kind == ElemKind::Block && !e.instance.empty()) {
        if (b.instance_elem.count(e.instance))
          problem(e.loc, fmt::format("instance '{}' is called twice in one body; each call of an instance "
                                     "needs a block of its own in a chart",
                                     e.instance));
        b.instance_elem[e.instance] = &e;
      }
      if ((e.kind == ElemKind::InVariable || e.kind == ElemKind::OutVariable || e.kind == ElemKind::InOutVariable) &&
          !e.modifier.empty())
        problem(e.loc, fmt::format("<{}> '{}' with {}: a modifier on a variable has no equivalent in a chart; put it on "
                                   "the block connector (negation) or use a block (NOT, R_TRIG, F_TRIG, SR, RS)",
                                   e.tag, e.expression, e.modifier));
      if (e.kind == ElemKind::Block)
        for (const auto* pins : {&e.inputs, &e.outputs})
          for (const auto& pin : *pins)
            if (!pin.storage.empty() || (pins == &e.outputs && !pin.edge.empty()))
              problem(pin.loc, fmt::format("{}.{}: a {} connector has no equivalent; use a block (SR, RS, R_TRIG)",
                                           e.instance.empty() ? e.type_name : e.instance, pin.formal,
                                           pin.storage.empty() ? pin.edge + "-edge" : "latching (" + pin.storage + ")"));
      if (e.kind == ElemKind::Other)
        problem(e.loc, fmt::format("<{}> in an FBD body: jumps, labels, returns and LD/SFC elements have no "
                                   "equivalent in a chart",
                                   e.tag));
    }
    // v := v, the variable wired straight back to itself, changes nothing: it is as if unwritten.
    for (auto& [var, ws] : b.writers)
      std::erase_if(ws, [&, name = var](const Elem* w) {
        if (w->in.links.size() != 1) return false;
        const auto src = b.by_id.find(w->in.links[0].ref);
        if (src == b.by_id.end() || src->second->kind != ElemKind::InVariable || upper(src->second->expression) != upper(name))
          return false;
        d.note(w->loc, fmt::format("'{} := {}' keeps '{}' as it is: unless something else writes it, it stays at its "
                                   "initial value",
                                   name, name, name));
        if (const auto g = global_writer.find(name); g != global_writer.end() && g->second.second == w) global_writer.erase(g);
        return true;
      });
    std::erase_if(b.writers, [](const auto& kv) { return kv.second.empty(); });
    // Only a call can compute something; an instance never called is an unused declaration.
    // A type the file takes from a tool's library, said once.
    for (const auto& v : pou.vars)
      if (!v.library.empty() && library_noted.insert(upper(v.alias)).second)
        d.note(v.loc, fmt::format("type {} of variable '{}' is not declared in the file: {} declares it as {}, and "
                                  "it is read so",
                                  v.alias, v.name, v.library, v.type));
    // What an enumeration's names are as numbers, and how a subrange is kept: said once per variable.
    for (const auto& v : pou.vars) {
      if (!v.enum_values.empty()) {
        std::string names;
        for (const auto& [name, number] : v.enum_values) names += fmt::format("{}{} = {}", names.empty() ? "" : ", ", name, number);
        d.note(v.loc, fmt::format("variable '{}' of enumeration {} is an INT in the chart, as matiec holds it: {}", v.name,
                                  v.enumeration, names));
      }
      if (!v.range_lower.empty())
        d.note(v.loc, fmt::format("variable '{}' ({} ({}..{})) is held as {} in the chart: a value outside {}..{} is kept "
                                  "as matiec's code keeps it (it defines a range check and calls it on no assignment), "
                                  "where IEC calls it an error",
                                  v.name, v.type, v.range_lower, v.range_upper, v.type, v.range_lower, v.range_upper));
    }
    // A type declared nowhere is neither a data type nor a function block: never guessed, never dropped.
    for (const auto& v : pou.vars)
      if (v.derived && !iec::is_standard(upper(v.type)) && !p.pou(v.type) && !b.instance_elem.count(v.name) &&
          unknown_type_reported.insert(&v).second)
        problem(v.loc, fmt::format("variable '{}': type '{}' is declared nowhere in the file: no <dataType> of that "
                                   "name, no function block, no IEC standard one; declare it (TYPE {} : INT in "
                                   "<dataTypes>) or import the library that has it",
                                   v.name, v.type, v.type));
    report_unused(pou, b);
    order_body(b);
  }

  // A variable no element of the body names does nothing there, and the chart leaves it out: an
  // in-out one, which would be part of the POU's interface, in a warning; the locals in one note.
  void report_unused(const Pou& pou, const Body& b) {
    if (!unused_reported.insert(&pou).second) return;  // once per POU, however many instances run it
    std::set<std::string> named;
    for (const Elem& e : pou.elems)
      if (!e.expression.empty()) named.insert(upper(e.expression.substr(0, e.expression.find_first_of(".[ "))));
    std::vector<std::string> locals;
    const SourceLoc* first = nullptr;
    for (const auto& v : pou.vars) {
      if (named.count(upper(v.name)) || b.instance_elem.count(v.name)) continue;
      if (v.kind == VarKind::InOut) {
        d.warning(v.loc, fmt::format("in-out variable '{}': no network of POU '{}' uses it, so the chart leaves it "
                                     "out of its interface (a chart has no in-out connectors)",
                                     v.name, pou.name));
      } else if ((v.kind == VarKind::Local || v.kind == VarKind::Temp) &&
                 !(v.derived && !iec::is_standard(upper(v.type)) && !p.pou(v.type))) {  // those are warned above
        locals.push_back(fmt::format("{} ({})", v.name, v.array_or_struct ? "array or structure" : v.type));
        if (!first) first = &v.loc;
      }
    }
    if (first)
      d.note(*first, fmt::format("POU '{}': {} local variable(s) no network uses, left out of the chart: {}", pou.name,
                                 locals.size(), fmt::join(locals, ", ")));
  }

  // The blocks a connection reads, through connectors, continuations and in-out variables.
  void sources(const Body& b, const plc::Link& l, std::vector<const Elem*>& out, int depth = 0) {
    const auto it = b.by_id.find(l.ref);
    if (it == b.by_id.end() || depth > 64) return;
    const Elem* e = it->second;
    if (e->kind == ElemKind::Block) {
      out.push_back(e);
    } else if (e->kind == ElemKind::Continuation) {
      if (const auto c = b.connectors.find(e->name); c != b.connectors.end())
        for (const auto& cl : c->second->in.links) sources(b, cl, out, depth + 1);
    } else if (e->kind == ElemKind::Connector || e->kind == ElemKind::InOutVariable) {
      for (const auto& cl : e->in.links) sources(b, cl, out, depth + 1);
    }
  }

  // The run sequence. With executionOrderId on every block (and distinct), the file's order.
  // Otherwise Beremiz's rule, which CODESYS's network order also meets: the assignments in
  // sheet order (top to bottom, left to right, then the file's order), each first running the
  // blocks its value comes from through wires, then the blocks nothing reads. A variable is
  // assigned where its assignment stands, so a block before it reads the previous cycle's value.
  // Which rule orders a body's blocks where executionOrderId does not (docs/porting.md, "Run
  // sequence"): CODESYS's networks; Beremiz's sheet order up to its Python 3 port of 2022-10-28
  // (commit 8b360aee, whose comparator, operator.eq under cmp_to_key, never says "less" and so
  // leaves the file's order), the file's order since, and in the OpenPLC Editor of 2024 built on it.
  enum class Rule { Codesys, Sheet, File };  // Codesys: numbered strictly, else networks in file order (fbchart too)
  Rule order_rule(std::string* why) const {
    if (opt.order == "sheet" || opt.order == "file") {
      *why = "--order " + opt.order;
      return opt.order == "sheet" ? Rule::Sheet : Rule::File;
    }
    if (p.product == "fbchart") {  // its export numbers every element, in the chart's run sequence
      *why = "written by fbchart, which numbers each element in its run sequence";
      return Rule::Codesys;
    }
    if (upper(p.product + " " + p.product_version).find("CODESYS") != std::string::npos) {
      *why = "written by CODESYS (its fileHeader), which runs a body's networks in their order";
      return Rule::Codesys;
    }
    if (!p.saved.empty() && p.saved < "2022-10-28") {
      *why = fmt::format("saved {}, when Beremiz still ran them in sheet order (top to bottom, left to right); "
                         "--order file for today's Beremiz",
                         p.saved.substr(0, 10));
      return Rule::Sheet;
    }
    *why = fmt::format("{}, so as Beremiz since 2022-10-28 and the OpenPLC Editor run them: in the file's order "
                       "(--order sheet for an older Beremiz)",
                       p.saved.empty() ? "the file has no date" : "saved " + p.saved.substr(0, 10));
    return Rule::File;
  }

  void order_body(Body& b) {
    const Pou& pou = *b.pou;
    std::vector<const Elem*> blocks, writes;
    for (const Elem& e : pou.elems) {
      if (e.kind == ElemKind::Block) blocks.push_back(&e);
      if (e.kind == ElemKind::OutVariable || e.kind == ElemKind::InOutVariable) writes.push_back(&e);
    }
    std::string why;
    const Rule rule = order_rule(&why);
    // CODESYS numbers every element of a CFC body; Beremiz runs its numbered elements (> 0) first.
    std::set<long> ids;
    bool numbered = !blocks.empty() && rule == Rule::Codesys;
    for (const Elem* e : blocks) numbered = numbered && e->exec_order >= 0 && ids.insert(e->exec_order).second;
    for (const Elem* e : writes)
      if (e->exec_order >= 0) numbered = numbered && ids.insert(e->exec_order).second;
    numbered = numbered && !(ids.size() == 1 && *ids.begin() == 0 && blocks.size() > 1);
    const bool unnumbered = std::any_of(blocks.begin(), blocks.end(), [](const Elem* e) { return e->exec_order <= 0; }) ||
                            std::any_of(writes.begin(), writes.end(), [](const Elem* e) { return e->exec_order <= 0; });
    if (!numbered && unnumbered && blocks.size() + writes.size() > 2 && !order_note) {
      d.note(pou.body_loc, fmt::format("POU '{}': blocks without an executionOrderId run by the rule of the tool that "
                                       "wrote the file: {}; each assignment after the blocks its value is wired from",
                                       pou.name, why));
      order_note = true;
    }
    std::set<const Elem*> stack;
    std::function<void(const Elem*)> pull = [&](const Elem* e) {
      if (b.rank.count(e) || stack.count(e)) return;  // done, or a wired loop: read as the previous cycle
      stack.insert(e);
      for (const auto* pins : {&e->inputs, &e->inouts})
        for (const auto& pin : *pins)
          for (const auto& l : pin.links) {
            std::vector<const Elem*> src;
            sources(b, l, src);
            for (const Elem* s : src)
              if (!numbered || s->exec_order < 0) pull(s);
          }
      stack.erase(e);
      b.rank[e] = static_cast<int>(b.order.size());
      b.order.push_back(e);
    };
    auto assign = [&](const Elem* w) {
      for (const auto& l : w->in.links) {
        std::vector<const Elem*> src;
        sources(b, l, src);
        for (const Elem* s : src)
          if (!numbered || s->exec_order < 0) pull(s);
      }
      if (!b.write_after.count(w->expression)) b.write_after[w->expression] = static_cast<int>(b.order.size());
      // The assignment is a place of its own: two with no block between them keep their order
      // (prev := m before m := 2 reads m's previous value).
      b.order.push_back(w);
    };
    auto sheet = [](const Elem* x, const Elem* y) {
      return std::tie(x->y, x->x, x->order) < std::tie(y->y, y->x, y->order);
    };
    if (numbered) {
      std::vector<const Elem*> items = blocks;
      for (const Elem* w : writes)
        if (w->exec_order >= 0) items.push_back(w);
      std::stable_sort(items.begin(), items.end(), [](auto* x, auto* y) { return x->exec_order < y->exec_order; });
      for (const Elem* e : items) e->kind == ElemKind::Block ? pull(e) : assign(e);
      for (const Elem* w : writes)
        if (w->exec_order < 0 && !b.write_after.count(w->expression)) b.write_after[w->expression] = static_cast<int>(b.order.size());
      return;
    }
    // Beremiz's PLCGenerator: the elements numbered above 0 by their number, then the assignments,
    // then the blocks nothing assigned pulled in, each list in sheet or file order.
    std::vector<const Elem*> first;
    if (rule != Rule::Codesys) {
      for (const auto* list : {&writes, &blocks})
        for (const Elem* e : *list)
          if (e->exec_order > 0) first.push_back(e);
      std::stable_sort(first.begin(), first.end(), [](auto* x, auto* y) { return x->exec_order < y->exec_order; });
      std::erase_if(writes, [](const Elem* e) { return e->exec_order > 0; });
      std::erase_if(blocks, [](const Elem* e) { return e->exec_order > 0; });
    }
    if (rule != Rule::File) {
      std::stable_sort(writes.begin(), writes.end(), sheet);
      std::stable_sort(blocks.begin(), blocks.end(), sheet);
    }
    for (const Elem* e : first) e->kind == ElemKind::Block ? pull(e) : assign(e);
    for (const Elem* w : writes) assign(w);
    for (const Elem* e : blocks) pull(e);
  }

  // Output variables of a body: the interface outputs of its chart.
  void finish_outputs(Body& b) {
    for (const auto& v : b.pou->vars) {
      // A program's written variables can be watched from outside (IEC: instance.var): outputs too.
      const bool watched = b.pou->kind == plc::PouKind::Program && !v.derived && !b.writers[v.name].empty() &&
                           (v.kind == VarKind::Local || v.kind == VarKind::Temp ||
                            (v.kind == VarKind::External && !global(v.name)));
      if (v.kind != VarKind::Output && v.address.rfind("%Q", 0) != 0 && !watched) continue;
      const std::string key = b.prefix + (v.original.empty() ? v.name : v.original);
      bool time = false;
      const auto t = chart_type(v, &time);
      if (!t) {
        problem(v.loc, type_problem(v));
        continue;
      }
      if (b.writers[v.name].empty()) {
        // It keeps its initial value: a block that gives that value stands for it.
        Val init;
        init.k = Val::K::Const;
        init.text = initial_text(v, *t, time);
        init.type = t;
        d.warning(v.loc, fmt::format("output variable '{}' is never written: it stays at its initial value {}", v.name,
                                     init.text));
        add_output(b, key, v, *t, time, &init);
        continue;
      }
      add_output(b, key, v, *t, time);
    }
  }

  void add_output(Body& b, const std::string& key, const Var& v, DataType t, bool time, const Val* value = nullptr) {
    Val from = value ? *value : resolve_var(b, v.name, v.loc, kEndOfCycle);
    if (from.k == Val::K::None) {
      if (opt.partial) d.warning(v.loc, fmt::format("output '{}' left out: what writes it was skipped", v.name));
      return;
    }
    if (from.k != Val::K::Node) {
      // A chart output comes from a block: a copy of the value, at the end of the cycle.
      const int n = copy_node(b, v.name, from, static_cast<int>(b.order.size()), v.loc);
      if (n < 0) return;
      emit_copies(b, static_cast<int>(b.order.size()));
      from.k = Val::K::Node;
      from.node = n;
      from.pin = from.type == DataType::BOOL ? "Q" : "Y";
    }
    for (const auto& o : b.chart->outputs)
      if (o.name == key) return;
    b.chart->names.insert(key);
    Signal s{key, t, time ? "s" : v.unit, v.doc, v.bico, {}, from, v.loc};
    b.chart->outputs.push_back(std::move(s));
  }

  // ---- checks of what was built, at the PLCopen places ----
  std::string val_text(const Chart& c, const Val& v) const {
    switch (v.k) {
      case Val::K::Const: return fmt::format("value=\"{}\"", html_escape(v.text));
      case Val::K::Param: return fmt::format("param=\"{}\"", v.text);
      case Val::K::Input: return fmt::format("input=\"{}\"", v.text);
      case Val::K::Node: return fmt::format("from=\"{}.{}\"", c.nodes[static_cast<std::size_t>(v.node)].name, v.pin);
      default: return {};
    }
  }

  // A literal without its unit (0.04, not 0.04s or 40ms): the importer writes a TIME's in s.
  static bool bare_number(const std::string& text) {
    return text.find_first_not_of("0123456789.eE+-") == std::string::npos;
  }

  // A TIME variable (held in s) that feeds a DCC time connector (ms): the parameter or input is
  // declared in ms, its value keeping its unit (0.1s), so the chart converts it. One that feeds a
  // connector in s as well cannot be both: an error at the second.
  void in_ms(Chart& c, const Val& v, const SourceLoc& at) {
    const auto retime = [&](std::string& unit, std::string& value) {
      if (unit == "ms") return;
      if (unit == "s" && bare_number(value)) {
        unit = "ms";
        if (!value.empty()) value += "s";  // an input without default stays without
        return;
      }
      problem(at, fmt::format("'{}' feeds a time connector in ms and one in {}: give each its own variable", v.text,
                              unit));
    };
    for (auto& q : c.params)
      if (q.name == v.text) retime(q.unit, q.value);
    for (auto& q : c.inputs)
      if (q.name == v.text) retime(q.unit, q.value);
  }

  // A connector that takes a time: a DCC block's (ms) or a drive model's in s.
  static bool time_pin(const PinSpec& p) { return p.time || p.unit == "s"; }

  // A function block's instance: a TIME literal keeps its unit (s) and a TIME variable is declared
  // in ms where the function block's input is, since its chart holds the input in the unit the
  // blocks inside read it in. Requires the function block's chart checked first.
  void check_subchart_pins(Chart& c, Node& n) {
    const auto it = subchart_of.find(n.fb->name);
    if (it == subchart_of.end() || !it->second) return;
    for (std::size_t k = 0; k < n.pins.size(); ++k) {
      auto& [pin, v] = n.pins[k];
      if (!v.time) continue;
      const SourceLoc at = k < n.pin_locs.size() ? n.pin_locs[k] : n.loc;
      for (const auto& in : it->second->inputs) {
        if (in.name != pin) continue;
        if (v.k == Val::K::Const && bare_number(v.text)) v.text += "s";
        else if ((v.k == Val::K::Param || v.k == Val::K::Input) && in.unit == "ms") in_ms(c, v, at);
      }
    }
  }

  void check_pins(Chart& c) {
    for (auto& n : c.nodes) {
      if (!n.bt) {
        if (n.fb) check_subchart_pins(c, n);
        continue;
      }
      for (std::size_t k = 0; k < n.pins.size(); ++k) {
        auto& [pin, v] = n.pins[k];
        const PinSpec* ps = nullptr;
        for (const auto& s : n.bt->pins)
          if (s.name == pin) ps = &s;
        if (!ps) continue;
        const SourceLoc at = k < n.pin_locs.size() ? n.pin_locs[k] : n.loc;
        if (v.k == Val::K::Const) {
          if (v.time && !ps->unit.empty() && !time_pin(*ps)) {
            problem(at, fmt::format("{}.{}: a duration on a connector that is not a time (unit '{}')", n.name, pin, ps->unit));
            continue;
          }
          // On a time connector a value carries its unit: a TIME's text is in s, a number on a DCC_ block's
          // time connector is in ms, as fbchart's export writes it (DCC's unit).
          if (ps->time && bare_number(v.text)) v.text += v.time ? "s" : "ms";
          std::string why;
          if (!fbc::parse_literal(v.text, ps->type, ps->unit, &why))
            problem(at, fmt::format("{}.{} ({} {}): {}", n.name, pin, n.type, type_name(ps->type), why));
          continue;
        }
        if (v.type && *v.type != ps->type)
          problem(at, fmt::format("{}.{}: a {} where {} takes {}; IEC would need a conversion here as well", n.name, pin,
                                  type_name(*v.type), n.type, type_name(ps->type)));
        else if (v.time && !ps->unit.empty() && !time_pin(*ps))
          problem(at, fmt::format("{}.{}: a TIME on a connector that is not a time", n.name, pin));
        else if (v.time && ps->time && ps->unit == "ms" && (v.k == Val::K::Param || v.k == Val::K::Input))
          in_ms(c, v, at);
        else if (!v.time && ps->time && (v.k == Val::K::Param || v.k == Val::K::Input))
          d.warning(at, fmt::format("{}.{} takes a time in ms; '{}' is a {} taken as milliseconds", n.name, pin, v.text,
                                    v.type ? type_name(*v.type) : "value"));
      }
    }
  }

  // ---- writing ----
  struct Writer {
    std::string text;
    std::vector<LineOrigin> origins;
    int line = 1;
    void put(const std::string& s, const SourceLoc& from) {
      if (from.file) origins.push_back({line, from});
      text += s;
      line += static_cast<int>(std::count(s.begin(), s.end(), '\n'));
    }
  };

  static std::string attr(const char* n, const std::string& v) {
    return v.empty() ? std::string() : fmt::format(" {}=\"{}\"", n, html_escape(v));
  }

  std::pair<std::string, std::vector<LineOrigin>> write(Chart& c) {
    Writer w;
    std::map<int, std::size_t> pos;
    for (std::size_t k = 0; k < c.sequence.size(); ++k) pos[c.sequence[k]] = k;
    w.put(fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- Imported by fbchart import plcopen from {} -->\n",
                      html_escape(path)),
          {});
    for (const auto& n : c.notes) w.put(fmt::format("<!-- {} -->\n", html_escape(n)), {});
    w.put(fmt::format("<chart name=\"{}\" baseClock=\"{}\"{}>\n  <runtimeGroups>\n", c.name, c.base_clock, attr("doc", c.doc)), p.loc);
    for (const auto& g : c.groups) {
      if (!g.comment.empty()) w.put(fmt::format("    <!-- {} -->\n", html_escape(g.comment)), g.loc);
      w.put(fmt::format("    <group number=\"{}\" sampling=\"{}\"/>\n", g.number, g.sampling), g.loc);
    }
    w.put("  </runtimeGroups>\n  <parameters>\n", {});
    for (const auto& q : c.params)
      w.put(fmt::format("    <param name=\"{}\" type=\"{}\" value=\"{}\"{}{}/>\n", q.name, type_name(q.type), q.value,
                        attr("unit", q.unit), attr("doc", q.doc)),
            q.loc);
    w.put("  </parameters>\n  <interface>\n", {});
    for (const auto& s : c.inputs)
      w.put(fmt::format("    <input name=\"{}\" type=\"{}\"{} default=\"{}\"{}{}/>\n", s.name, type_name(s.type),
                        attr("unit", s.unit), s.value, attr("bico", s.bico), attr("doc", s.doc)),
            s.loc);
    for (const auto& s : c.outputs)
      w.put(fmt::format("    <output name=\"{}\" type=\"{}\"{} {}{}{}/>\n", s.name, type_name(s.type), attr("unit", s.unit),
                        val_text(c, s.from), attr("bico", s.bico), attr("doc", s.doc)),
            s.loc);
    w.put("  </interface>\n  <blocks>\n", {});
    // Group by group, each in its run sequence: the chart's document order is its run sequence.
    std::vector<int> groups;
    for (const auto& g : c.groups) groups.push_back(g.number);
    for (const int g : groups)
      for (const int id : c.sequence) {
        const Node& n = c.nodes[static_cast<std::size_t>(id)];
        if (n.group != g) continue;
        std::string pins;
        for (const auto& [pin, v] : n.pins) {
          if (v.k == Val::K::None) continue;
          std::string extra;
          if (v.k == Val::K::Node) {
            const Node& src = c.nodes[static_cast<std::size_t>(v.node)];
            if (v.feedback || (src.group == n.group && pos.count(v.node) && pos[v.node] >= pos[id])) extra = " feedback=\"true\"";
          }
          pins += fmt::format("<pin name=\"{}\" {}{}/>", pin, val_text(c, v), extra);
        }
        if (n.fb) {
          std::string params;
          for (const auto& q : n.bound_params) params += fmt::format("<param name=\"{}\" param=\"{}\"/>", q, q);
          w.put(fmt::format("    <subchart name=\"{}\" file=\"{}\" group=\"{}\">{}{}</subchart>\n", n.name, html_escape(n.file),
                            n.group, params, pins),
                n.loc);
        }
        else
          w.put(fmt::format("    <block type=\"{}\" name=\"{}\" group=\"{}\"{}>{}</block>\n", n.type, n.name, n.group,
                            attr("comment", n.comment), pins),
                n.loc);
      }
    w.put("  </blocks>\n</chart>\n", {});
    return {w.text, w.origins};
  }

  // ---- the project ----
  PlcopenImport run() {
    PlcopenImport result;
    auto proj = plc::read_project(xml, path, d);
    if (!proj) return result;
    p = std::move(*proj);
    for (const auto& u : p.unknown) {
      if (u.discardable)
        d.note(u.loc, fmt::format("{} ignored: it says handleUnknown=\"discard\"", u.what));
      else
        problem(u.loc, fmt::format("{}: fbchart does not know what it means, so it cannot keep it", u.what));
    }
    auto top = std::make_unique<Chart>();
    top->name = as_identifier(p.name.empty() ? "imported" : p.name);
    if (top->name != p.name && !p.name.empty())
      top->notes.push_back(fmt::format("project name '{}' written as the identifier '{}'", p.name, top->name));
    top->file = opt.chart_file;
    top->doc = p.chart_doc;
    charts.push_back(std::move(top));
    Chart& c = *charts[0];

    // Program instances: from the tasks, or the one program of the file.
    struct Instance {
      std::string name;
      const Pou* pou;
      const plc::Task* task;
    };
    std::vector<Instance> instances;
    std::vector<const plc::Task*> tasks;
    for (const auto& t : p.tasks) {
      if (t.name.empty()) {
        for (const auto& [iname, type] : t.instances)
          if (const Pou* pou = p.pou(type); pou && (opt.program.empty() || pou->name == opt.program)) {
            d.warning(t.loc, fmt::format("program instance '{}' belongs to no task: it runs in a group of its own every "
                                         "{} (--sampling)",
                                         iname, opt.sampling));
            instances.push_back({iname, pou, nullptr});
          }
        continue;
      }
      if (!t.single.empty() || t.interval.empty()) {
        problem(t.loc, fmt::format("task '{}' is triggered by an event ('{}'), not cyclic: a runtime group runs at a "
                                   "fixed sampling time",
                                   t.name, t.single));
        continue;
      }
      tasks.push_back(&t);
      for (const auto& [iname, type] : t.instances) {
        const Pou* pou = p.pou(type);
        if (!pou) {
          problem(t.loc, fmt::format("task '{}' runs '{}', which no POU of the file declares", t.name, type));
          continue;
        }
        if (!opt.program.empty() && pou->name != opt.program) continue;
        instances.push_back({iname, pou, &t});
      }
    }
    if (p.tasks.empty() || (tasks.empty() && instances.empty() && !d.has_errors())) {
      std::vector<const Pou*> programs;
      for (const auto& pou : p.pous)
        if (pou.kind == plc::PouKind::Program && (opt.program.empty() || pou.name == opt.program)) programs.push_back(&pou);
      if (programs.size() != 1) {
        std::string names;
        for (const auto& pou : p.pous)
          if (pou.kind == plc::PouKind::Program) names += (names.empty() ? "" : ", ") + pou.name;
        d.error(p.loc, programs.empty()
                           ? fmt::format("no program to import{}; the file's programs: {}",
                                         opt.program.empty() ? "" : " named '" + opt.program + "'",
                                         names.empty() ? "none" : names)
                           : fmt::format("no task says which program runs; name one with --program (of {})", names));
        return result;
      }
      instances.push_back({programs[0]->name, programs[0], nullptr});
    }
    if (!opt.program.empty() && instances.empty()) {
      d.error(p.loc, fmt::format("--program {}: no task runs a program of that name", opt.program));
      return result;
    }

    // Runtime groups: one per task, in the order the tasks run at a shared instant.
    std::vector<std::int64_t> intervals;
    std::map<const plc::Task*, int> group_of_task;
    std::vector<const plc::Task*> sorted = tasks;
    std::stable_sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->priority < b->priority; });
    std::set<int> taken;
    for (const auto* t : sorted) {
      std::string why;
      const auto span = iec::interval_ns(t->interval, &why);
      if (!span || *span <= 0) {
        problem(t->loc, fmt::format("task '{}': {}", t->name,
                                    span ? fmt::format("interval '{}' is no positive cycle time", t->interval) : why));
        continue;
      }
      const auto ns = static_cast<std::int64_t>(std::llround(*span));
      intervals.push_back(ns);
      int number = static_cast<int>(c.groups.size()) + 1;
      if (t->name.rfind("group", 0) == 0 && is_identifier(t->name) && std::all_of(t->name.begin() + 5, t->name.end(), ::isdigit) &&
          t->name.size() > 5)
        number = std::atoi(t->name.c_str() + 5);
      while (taken.count(number)) ++number;
      taken.insert(number);
      group_of_task[t] = number;
      c.groups.push_back({number, format_duration(ns), fmt::format("task '{}' (priority {}, interval {})", t->name,
                                                                     t->priority, t->interval),
                          t->loc});
    }
    // fbchart runs faster groups first at a shared tick; IEC runs the higher priority first.
    for (const auto* a : sorted)
      for (const auto* b : sorted)
        if (group_of_task.count(a) && group_of_task.count(b) && a->priority < b->priority) {
          const auto ia = iec::interval_ns(a->interval, nullptr), ib = iec::interval_ns(b->interval, nullptr);
          if (ia && ib && *ia > *ib)
            d.warning(a->loc, fmt::format("task '{}' has a higher priority than the faster task '{}': where both are due "
                                          "IEC runs '{}' first, fbchart the faster group",
                                          a->name, b->name, a->name));
        }
    const bool untasked = std::any_of(instances.begin(), instances.end(), [](const Instance& i) { return !i.task; });
    int untasked_group = 1;
    for (const auto& g : c.groups) untasked_group = std::max(untasked_group, g.number + 1);
    // --sampling: the cycle of programs no task runs.
    std::optional<std::int64_t> ns;
    if (untasked) {
      std::string why;
      ns = parse_duration_ns(opt.sampling, &why);
      if (!ns || *ns <= 0) {
        d.error({}, fmt::format("--sampling {}: {}", opt.sampling, why));
        return result;
      }
      intervals.push_back(*ns);
    }
    if (untasked && !tasks.empty()) {
      c.groups.push_back({untasked_group, format_duration(*ns),
                          fmt::format("programs no task runs: the cycle time {} is the import's --sampling", format_duration(*ns)),
                          p.loc});
    }
    if (tasks.empty() && !instances.empty()) {
      d.warning(instances[0].pou->loc, fmt::format("no task gives program '{}' a cycle time: it runs in group 1 every "
                                                   "{} ({}--sampling)",
                                                   instances[0].pou->name, format_duration(*ns),
                                                   opt.sampling == PlcopenImportOptions{}.sampling ? "the default of " : ""));
      c.groups.push_back({1, format_duration(*ns),
                          fmt::format("no task in {}: the cycle time {} is the import's --sampling, not the file's",
                                      path, format_duration(*ns)),
                          instances[0].pou->loc});
    }
    if (c.groups.empty()) return result;  // nothing can run; the reasons are said
    std::int64_t base = p.base_clock_ns;
    if (base == 0) base = std::accumulate(intervals.begin(), intervals.end(), std::int64_t{0},
                                          [](std::int64_t a, std::int64_t b) { return std::gcd(a, b); });
    c.base_clock = format_duration(base);
    std::sort(c.groups.begin(), c.groups.end(), [](const Group& a, const Group& b) { return a.number < b.number; });

    // Names of two instances' locals and blocks would clash: each gets its instance's prefix then.
    const bool prefix = instances.size() > 1 && [&] {
      std::set<std::string> seen;
      for (const auto& i : instances)
        for (const Elem& e : i.pou->elems)
          if (e.kind == ElemKind::Block && !e.instance.empty() && !seen.insert(e.instance).second) return true;
      std::set<const Pou*> pous;
      for (const auto& i : instances)
        if (!pous.insert(i.pou).second) return true;
      return false;
    }();
    for (const auto& i : instances) {
      if (i.pou->body != "FBD") {
        problem(i.pou->body_loc.file ? i.pou->body_loc : i.pou->loc,
                fmt::format("program '{}' has {} body; only FBD bodies can be imported (ST, IL, LD and SFC cannot)",
                            i.pou->name, i.pou->body.empty() ? "no" : "an " + i.pou->body));
        continue;
      }
      auto body = std::make_unique<Body>();
      body->pou = i.pou;
      body->chart = &c;
      body->group = i.task ? group_of_task[i.task] : tasks.empty() ? 1 : untasked_group;
      body->prefix = prefix ? as_identifier(i.name) + "_" : "";
      bodies.push_back(std::move(body));
    }
    const std::size_t programs = bodies.size();
    for (std::size_t k = 0; k < programs; ++k) prepare(*bodies[k]);
    // The interface and fbchart's parameters in the order they are declared, read or not.
    for (std::size_t k = 0; k < programs; ++k)
      for (const auto& v : bodies[k]->pou->vars)
        if (v.kind == VarKind::Input || v.address.rfind("%I", 0) == 0) resolve_var(*bodies[k], v.name, v.loc, kEndOfCycle);
    if (!bodies.empty())
      for (const auto& g : p.globals)
        if (const std::string list = global_list(g.name); (list == "inputs" || list == "parameters") && g.qualified.empty())
          for (std::size_t k = 0;; ++k) {
            if (k == programs) {
              // Declared, read by no program: kept, as the chart had it (check warns about it).
              bool time = false;
              if (const auto t = chart_type(g, &time); t && list == "parameters")
                add_param(c, g.original.empty() ? g.name : g.original, g, *t, time);
              else if (t)
                add_input(c, g.original.empty() ? g.name : g.original, g, *t, time);
              break;
            }
            if (bodies[k]->pou->var(g.name)) {
              resolve_var(*bodies[k], g.name, g.loc, kEndOfCycle);
              break;
            }
          }
    for (std::size_t k = 0; k < programs; ++k) expand_all(*bodies[k]);
    for (std::size_t k = 0; k < programs; ++k) emit_all(*bodies[k]);
    for (std::size_t k = 0; k < programs; ++k) finish_outputs(*bodies[k]);
    // Globals: fbchart's lists say what each is; another tool's written globals are outputs.
    for (const auto& g : p.globals) {
      const std::string list = global_list(g.name);
      const auto w = global_writer.find(g.name);
      if (w == global_writer.end() || list == "signals") continue;
      bool time = false;
      const auto t = chart_type(g, &time);
      if (!t) {
        problem(g.loc, type_problem(g));
        continue;
      }
      add_output(*w->second.first, g.original.empty() ? g.name : g.original, g, *t, time);
    }
    for (std::size_t k = 0; k < programs; ++k) end_of_cycle(*bodies[k]);
    // A function block's chart is made after the chart that first calls it: backwards, each is
    // checked before its callers read its inputs' units.
    for (auto ch = charts.rbegin(); ch != charts.rend(); ++ch) check_pins(**ch);
    if (d.has_errors()) return result;
    for (auto& ch : charts) {
      auto [text, origins] = write(*ch);
      result.files.push_back({ch->file, text});
      result.origins.push_back(std::move(origins));
    }
    if (d.has_errors()) result = {};
    return result;
  }
};

}  // namespace

PlcopenImport plcopen_import(std::string_view xml, const std::string& path, const PlcopenImportOptions& options,
                             Diagnostics& diags) {
  return Importer{xml, path, options, diags, {}, {}, {}, {}, {}, {}, false, {}, {}}.run();
}

}  // namespace fbc::port
