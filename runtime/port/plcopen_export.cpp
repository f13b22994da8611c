// A chart as a PLCopen TC6 XML 2.01 project another IEC 61131-3 tool imports:
// - each DCC block type it uses is declared as a function block type (DCC_ADD,
//   DCC_PIC ...) with its interface, so the file stands alone and no name meets
//   an IEC keyword or standard function;
// - one program per runtime group, run by a task at the group's sampling time,
//   with every block instance declared as a local variable of its type;
// - the interface, the parameters and the signals between groups as global
//   variables, with units and BICO in fbchart's addData so re-import is lossless.
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>

#include "engine/units.hpp"
#include "runtime/io/format.hpp"
#include "runtime/port/document.hpp"
#include "runtime/port/nested.hpp"
#include "runtime/port/plcopen.hpp"
#include "runtime/port/plcopen_iec.hpp"

namespace fbc::port {

namespace {

constexpr double kColumn = 260, kRow = 40;  // layout grid of the FBD bodies (no meaning beyond display)

// IEC 61131-3 literals: a REAL has a '.', BOOL is TRUE/FALSE.
std::string iec_literal(double v, DataType t) {
  if (t == DataType::BOOL) return v != 0 ? "TRUE" : "FALSE";
  std::string s = format_value(v, t);
  if (is_integer(t) || s.find_first_of(".n") != std::string::npos) return s;  // "nan"/"inf" cannot occur
  const auto e = s.find('e');
  return e == std::string::npos ? s + ".0" : s.substr(0, e) + ".0" + s.substr(e);
}

// In ms, a fraction where needed (T#0.125ms): matiec reads no us or ns unit (T#125us is refused).
std::string iec_duration(std::int64_t ns) {
  if (ns % 1'000'000 == 0) return fmt::format("T#{}ms", ns / 1'000'000);
  std::string frac = fmt::format("{:06d}", ns % 1'000'000);
  frac.erase(frac.find_last_not_of('0') + 1);
  return fmt::format("T#{}.{}ms", ns / 1'000'000, frac);
}

std::string fbc_data(const std::string& what, const std::string& attrs) {
  return fmt::format("<addData><data name=\"urn:fbchart:{}\" handleUnknown=\"discard\"><fbc:{} {}/></data></addData>",
                     what, what, attrs);
}

using iec::safe_name;

std::string fb_type(const BlockType& t) { return fmt::format("DCC_{}", t.name); }

// A DCC connector as a variable of its DCC_ function block: PIC's EN would be every call's enable
// input, so it is EN_v (the import reads it back).
std::string pin_var(std::string_view pin) { return safe_name(pin); }

struct Var {
  std::string name;
  DataType type = DataType::REAL;
  std::string unit, bico, doc;
  const std::string* initial = nullptr;
  std::string qualified;  // a sub-chart's parameter: its name in the chart ("load.Jem")
};

std::string variable(const std::string& indent, const Var& v) {
  const std::string name = safe_name(v.name);
  std::string s = fmt::format("{}<variable name=\"{}\"><type><{}/></type>", indent, html_escape(name), type_name(v.type));
  if (v.initial) s += fmt::format("<initialValue><simpleValue value=\"{}\"/></initialValue>", html_escape(*v.initial));
  std::string data;
  if (!v.unit.empty()) data += fmt::format("<data name=\"urn:fbchart:unit\" handleUnknown=\"discard\"><fbc:unit value=\"{}\"/></data>", html_escape(v.unit));
  if (!v.bico.empty()) data += fmt::format("<data name=\"urn:fbchart:bico\" handleUnknown=\"discard\"><fbc:bico value=\"{}\"/></data>", html_escape(v.bico));
  if (name != v.name) data += fmt::format("<data name=\"urn:fbchart:name\" handleUnknown=\"discard\"><fbc:name value=\"{}\"/></data>", html_escape(v.name));
  if (!v.qualified.empty())
    data += fmt::format("<data name=\"urn:fbchart:qualified\" handleUnknown=\"discard\"><fbc:qualified value=\"{}\"/></data>",
                        html_escape(v.qualified));
  if (!data.empty()) s += "<addData>" + data + "</addData>";
  if (!v.doc.empty()) s += fmt::format("<documentation><xhtml:p>{}</xhtml:p></documentation>", html_escape(v.doc));
  return s + "</variable>\n";
}

std::string signal_global(const PortChart& c, int block, int pin) {
  const PortBlock& b = c.blocks[static_cast<std::size_t>(block)];
  return fmt::format("{}_{}", b.dcc_name, b.type->pins[static_cast<std::size_t>(pin)].name);
}

// The ST bodies of runtime/port/st/TYPE.st, by DCC type (the REAL forms), and FINITE, DCC's
// rule for a REAL result as a function.
constexpr std::pair<std::string_view, std::string_view> kStBodies[] = {
#include "st_bodies.inc"
};

}  // namespace

std::vector<std::string_view> st_body_types() {
  std::vector<std::string_view> v;
  for (const auto& [name, text] : kStBodies) v.push_back(name);
  return v;
}

std::string_view st_body_source(std::string_view type) {
  for (const auto& [name, text] : kStBodies)
    if (name == type) return text;
  return {};
}

namespace {

struct StBody {
  std::string locals;  // <variable> elements of its VAR ... END_VAR
  std::string text;    // the statements
  bool uses_ta = false;  // reads TA_MS, its group's sampling time in ms
};

// A local's ST type as TC6 writes it: <REAL/>, or ARRAY [0..128] OF REAL as <array> with its
// dimension and base type.
std::string tc6_type(const std::string& st) {
  unsigned lower = 0, upper = 0;
  char base[32] = {};
  if (std::sscanf(st.c_str(), "ARRAY [%u..%u] OF %31s", &lower, &upper, base) == 3)
    return fmt::format("<array><dimension lower=\"{}\" upper=\"{}\"/><baseType><{}/></baseType></array>", lower, upper,
                       base);
  return fmt::format("<{}/>", st);
}

// A body file as the export writes it: its VAR ... END_VAR as <variable> elements, the rest as text.
StBody parse_body(std::string_view text) {
  StBody b;
  std::string_view rest = text;
  const auto var = rest.find("\nVAR\n"), end = rest.find("\nEND_VAR\n");
  if (var != std::string_view::npos && end != std::string_view::npos && var < end) {
    std::istringstream decls{std::string(rest.substr(var + 5, end - var - 5))};
    for (std::string line; std::getline(decls, line);) {
      // name : TYPE;  or  name : TYPE := value;
      const auto colon = line.find(':'), semi = line.find(';');
      if (colon == std::string::npos || semi == std::string::npos) continue;
      auto trim = [](std::string s) {
        s.erase(0, s.find_first_not_of(' '));
        s.erase(s.find_last_not_of(' ') + 1);
        return s;
      };
      const auto assign = line.find(":=", colon + 1);
      const std::string type = trim(line.substr(colon + 1, (assign == std::string::npos ? semi : assign) - colon - 1));
      const std::string init =
          assign == std::string::npos
              ? std::string()
              : fmt::format("<initialValue><simpleValue value=\"{}\"/></initialValue>", trim(line.substr(assign + 2, semi - assign - 2)));
      b.locals += fmt::format("            <variable name=\"{}\"><type>{}</type>{}</variable>\n",
                              trim(line.substr(0, colon)), tc6_type(type), init);
    }
    b.text = std::string(rest.substr(0, var + 1)) + std::string(rest.substr(end + 9));
  } else {
    b.text = std::string(rest);
  }
  b.uses_ta = b.text.find("TA_MS") != std::string::npos;
  return b;
}

// The body of `type`, parsed once for the whole process (the export asks per block instance).
const StBody* st_body(std::string_view type) {
  static const std::map<std::string_view, StBody> kParsed = [] {
    std::map<std::string_view, StBody> m;
    for (const auto& [name, text] : kStBodies) m.emplace(name, parse_body(text));
    return m;
  }();
  const auto it = kParsed.find(type);
  return it == kParsed.end() ? nullptr : &it->second;
}

std::string st_element(const std::string& text) {
  return fmt::format("<body>\n          <ST>\n            <xhtml:p><![CDATA[{}]]></xhtml:p>\n          </ST>\n"
                     "        </body>",
                     text);
}

// DCC_FINITE(V): the function the bodies give each REAL result through.
std::string finite_pou() {
  return fmt::format("      <pou name=\"DCC_FINITE\" pouType=\"function\">\n        <interface>\n"
                     "          <returnType><REAL/></returnType>\n          <inputVars>\n"
                     "            <variable name=\"V\"><type><REAL/></type></variable>\n          </inputVars>\n"
                     "        </interface>\n        {}\n      </pou>\n",
                     st_element(st_body("FINITE")->text));
}

// The function block type a DCC block type is declared as: its connectors, their defaults and units,
// and where runtime/port/st has it, the body that computes what the block computes.
std::string dcc_type_pou(const BlockType& t) {
  const auto body = st_body(t.name);
  std::string ins, outs;
  if (body && body->uses_ta) {
    const std::string init = "1.0";
    Var ta{"TA_MS", DataType::REAL, "ms", {}, "the sampling time of the instance's runtime group, in ms", &init, {}};
    ins += variable("            ", ta);
  }
  for (const auto& p : t.pins) {
    Var v{pin_var(p.name), p.type, std::string(p.unit), {}, std::string(p.doc), nullptr, {}};
    if (p.dir == PinDir::In) {
      const std::string init = iec_literal(p.init, p.type);
      v.initial = &init;
      ins += variable("            ", v);
    } else {
      outs += variable("            ", v);
    }
  }
  if (body)
    return fmt::format("      <pou name=\"{}\" pouType=\"functionBlock\">\n        <interface>\n"
                       "          <inputVars>\n{}          </inputVars>\n          <outputVars>\n{}          </outputVars>\n"
                       "{}"
                       "        </interface>\n        {}\n        {}\n"
                       "        <documentation><xhtml:p>DCC free block {}: {}. The body computes what fbchart's block "
                       "computes (docs/blocks.md), in REAL.</xhtml:p></documentation>\n      </pou>\n",
                       fb_type(t), ins, outs,
                       body->locals.empty() ? "" : "          <localVars>\n" + body->locals + "          </localVars>\n",
                       st_element(body->text), fbc_data("dccType", fmt::format("name=\"{}\"", t.name)), t.name,
                       html_escape(std::string(t.summary)));
  return fmt::format("      <pou name=\"{}\" pouType=\"functionBlock\">\n        <interface>\n"
                     "          <inputVars>\n{}          </inputVars>\n          <outputVars>\n{}          </outputVars>\n"
                     "        </interface>\n        {}\n"
                     "        <documentation><xhtml:p>DCC free block {}: {}. Its algorithm is DCC's; fbchart's "
                     "docs/blocks.md states it. Declared without a body: a tool that runs it needs the block's own "
                     "implementation.</xhtml:p></documentation>\n      </pou>\n",
                     fb_type(t), ins, outs, fbc_data("dccType", fmt::format("name=\"{}\"", t.name)), t.name,
                     html_escape(std::string(t.summary)));
}

// The runtime groups (indices) the blocks of nested chart k run in, its sub-charts' included.
std::set<int> chart_groups(const PortChart& c, const NestedView& nv, int k) {
  std::set<int> groups;
  for (std::size_t b = 0; b < c.blocks.size(); ++b)
    for (int w = nv.chart_of[b]; w >= 0; w = nv.charts[static_cast<std::size_t>(w)].parent)
      if (w == k) groups.insert(c.blocks[b].group);
  return groups;
}

// Nested chart w, or the chart it is in that sits directly in `at` (w itself when it is `at`).
int child_toward(const NestedView& nv, int w, int at) {
  while (w != at && w > 0 && nv.charts[static_cast<std::size_t>(w)].parent != at) w = nv.charts[static_cast<std::size_t>(w)].parent;
  return w;
}

// The FBD bodies being written: blocks by key (a flat block index, or -1 - k for the instance of
// nested chart k), with their connections; inVariables and outVariables beside them.
struct Conn {
  enum class Kind { None, Wire, Expr } kind = Kind::None;
  int key = 0;          // Wire: the block or instance read
  std::string formal;   // Wire: its output
  std::string expr;     // Expr: a literal or a variable name
  bool variable = false;  // Expr names a global (an external variable of the POU)
};

struct Body {
  std::string vars_in, blocks, vars_out, locals;
  std::set<std::string> externals;
  std::map<int, int> id;   // key -> localId
  std::map<int, int> row;  // key -> its row on the sheet, fixed before any block is written
  int next_id = 1, seq = 0;
};

// The sheet's geometry: a block's inputs on its left edge, its outputs on its right, 20 apart; a
// variable's point on its edge. Beremiz's generator reads a connection's last point (where the
// wire leaves its source) and, without a formalParameter, finds the output there.
constexpr double kBlockWidth = 120, kPin = 20, kVarWidth = 80;

class Exporter {
 public:
  Exporter(const PortChart& c, const NestedView* nv) : c_(c), nv_(nv) {
    for (const auto& p : c.params) global_type_[p.dcc_name] = p.type;
    for (const auto& i : c.inputs) global_type_[i.name] = i.type;
    for (const auto& o : c.outputs) global_type_[o.name] = o.type;
    // IEC names are one whatever their case: the chart's own that differ only so are said (an IEC
    // tool reads them as one variable), and a signal between groups takes a name of its own.
    std::map<std::string, std::string> upper_of;
    for (const auto& [n, t] : global_type_)
      if (const auto [it, fresh] = upper_of.emplace(iec::upper(safe_name(n)), n); !fresh)
        case_clashes_.push_back(fmt::format("'{}' and '{}'", it->second, n));
    for (const auto& b : c.blocks)
      for (std::size_t k = 0; k < b.in.size(); ++k)
        if (b.type->pins[k].dir == PinDir::In && b.in[k].kind == Source::Kind::Block &&
            c.blocks[static_cast<std::size_t>(b.in[k].index)].group != b.group &&
            !crossing_.count({b.in[k].index, b.in[k].pin})) {
          const std::string base = signal_global(c, b.in[k].index, b.in[k].pin);
          std::string name = base;
          for (int n = 1; upper_of.count(iec::upper(safe_name(name))); ++n) name = fmt::format("{}_{}", base, n);
          upper_of.emplace(iec::upper(safe_name(name)), name);
          crossing_[{b.in[k].index, b.in[k].pin}] = name;
        }
    for (const auto& [bp, name] : crossing_) global_type_[name] = pin(bp.first, bp.second).type;
    for (const auto& [n, t] : global_type_) globals_upper_.insert(iec::upper(safe_name(n)));
    for (const auto& b : c.blocks) types_[std::string(b.type->name)] = b.type;
  }

  std::string run() {
    std::string pous;
    bool finite = false;
    for (const auto& [name, t] : types_) {
      pous += dcc_type_pou(*t);
      if (const auto b = st_body(t->name); b && b->text.find("DCC_FINITE") != std::string::npos) finite = true;
    }
    if (finite) pous += finite_pou();
    if (nv_) {
      for (std::size_t k = nv_->charts.size(); k-- > 1;) pous += subchart_pou(static_cast<int>(k));
    }
    for (std::size_t gi = 0; gi < c_.groups.size(); ++gi) pous += program_pou(static_cast<int>(gi));
    return project(pous);
  }

 private:
  const PinSpec& pin(int block, int p) const {
    return c_.blocks[static_cast<std::size_t>(block)].type->pins[static_cast<std::size_t>(p)];
  }
  int chart_of(int b) const { return nv_ ? nv_->chart_of[static_cast<std::size_t>(b)] : 0; }
  const NestedChart& chart(int k) const { return nv_->charts[static_cast<std::size_t>(k)]; }
  std::string fb_name(int k) const {
    std::string n = chart(k).path;
    std::replace(n.begin(), n.end(), '/', '_');
    return n;
  }
  // A sub-chart's blocks run in one group (or the whole export is flat): that group's index.
  int group_of_chart(int k) const {
    const auto g = chart_groups(c_, *nv_, k);
    return g.empty() ? 0 : *g.begin();
  }
  // The output interface of chart w made on (block, pin); -1 if none.
  int output_iface(int w, int block, int p) const {
    const auto& f = chart(w).ifaces;
    for (std::size_t k = 0; k < f.size(); ++k)
      if (!f[k].input && f[k].block == block && f[k].pin == p) return static_cast<int>(k);
    return -1;
  }

  // How a connector reads a flat source, seen from chart `at` in group `group`.
  Conn conn(const Source& s, DataType t, int at, int group) const {
    Conn x;
    switch (s.kind) {
      case Source::Kind::Default: break;
      case Source::Kind::Constant: x = {Conn::Kind::Expr, 0, {}, iec_literal(s.value, t), false}; break;
      case Source::Kind::Param:
        x = {Conn::Kind::Expr, 0, {}, safe_name(c_.params[static_cast<std::size_t>(s.index)].dcc_name), true};
        break;
      case Source::Kind::Input: x = {Conn::Kind::Expr, 0, {}, safe_name(c_.inputs[static_cast<std::size_t>(s.index)].name), true}; break;
      case Source::Kind::Block: {
        if (c_.blocks[static_cast<std::size_t>(s.index)].group != group) {
          x = {Conn::Kind::Expr, 0, {}, crossing_.at({s.index, s.pin}), true};
          break;
        }
        const int w = nv_ ? child_toward(*nv_, chart_of(s.index), at) : 0;
        if (w == at) {
          x = {Conn::Kind::Wire, s.index, pin_var(pin(s.index, s.pin).name), {}, false};
        } else {
          const int i = output_iface(w, s.index, s.pin);
          x = {Conn::Kind::Wire, -1 - w, i >= 0 ? chart(w).ifaces[static_cast<std::size_t>(i)].name : "?", {}, false};
        }
        break;
      }
    }
    return x;
  }

  static std::string instance_name(std::set<std::string>& taken, const std::string& name) {
    // A name taken (a global, another instance, whatever its case) gets _b, _b2, ...: IEC allows no
    // name that ends in '_'.
    const std::string base = safe_name(name);
    std::string n = base;
    for (int k = 1; taken.count(iec::upper(n)); ++k) n = base + (k == 1 ? "_b" : fmt::format("_b{}", k));
    taken.insert(iec::upper(n));
    return n;
  }

  static double block_y(const Body& body, int key) { return kRow * (1 + 3 * body.row.at(key)); }

  // Where output `formal` of the block or sub-chart instance `key` sits on the sheet.
  std::pair<double, double> output_point(const Body& body, int key, const std::string& formal) const {
    int k = 0, found = 0;
    if (key >= 0) {
      for (const auto& p : c_.blocks[static_cast<std::size_t>(key)].type->pins)
        if (p.dir == PinDir::Out) {
          if (pin_var(p.name) == formal) found = k;
          ++k;
        }
    } else {
      for (const auto& f : chart(-1 - key).ifaces)
        if (!f.input) {
          if (f.name == formal) found = k;
          ++k;
        }
    }
    return {2 * kColumn + kBlockWidth, block_y(body, key) + kPin * (1 + found)};
  }

  void block(Body& body, int key, const std::string& type, const std::string& inst, const std::string& original,
             const std::vector<std::pair<std::string, Conn>>& ins, const std::vector<std::string>& outs,
             const std::string& comment = {}) {
    const int id = body.id.at(key);
    const double x = 2 * kColumn, y = block_y(body, key);
    std::string in_text, out_text;
    int in_row = 0;
    for (const auto& [name, cn] : ins) {
      if (cn.kind == Conn::Kind::None) {
        in_text += fmt::format("              <variable formalParameter=\"{}\"><connectionPointIn/></variable>\n", name);
        ++in_row;
        continue;
      }
      const double px = x, py = y + kPin * (1 + in_row);
      const std::string at = fmt::format("<relPosition x=\"0\" y=\"{}\"/>", kPin * (1 + in_row));
      ++in_row;
      if (cn.kind == Conn::Kind::Wire) {
        const auto [sx, sy] = output_point(body, cn.key, cn.formal);
        in_text += fmt::format("              <variable formalParameter=\"{}\"><connectionPointIn>{}<connection "
                               "refLocalId=\"{}\" formalParameter=\"{}\"><position x=\"{}\" y=\"{}\"/>"
                               "<position x=\"{}\" y=\"{}\"/></connection></connectionPointIn></variable>\n",
                               name, at, body.id.at(cn.key), cn.formal, px, py, sx, sy);
      } else {
        if (cn.variable) body.externals.insert(cn.expr);
        const int v = body.next_id++;
        const double vx = x - kColumn, vy = py - kPin / 2;
        body.vars_in += fmt::format("          <inVariable localId=\"{}\" width=\"{}\" height=\"{}\"><position x=\"{}\" "
                                    "y=\"{}\"/><connectionPointOut><relPosition x=\"{}\" y=\"{}\"/></connectionPointOut>"
                                    "<expression>{}</expression></inVariable>\n",
                                    v, kVarWidth, kPin, vx, vy, kVarWidth, kPin / 2, html_escape(cn.expr));
        in_text += fmt::format("              <variable formalParameter=\"{}\"><connectionPointIn>{}<connection "
                               "refLocalId=\"{}\"><position x=\"{}\" y=\"{}\"/><position x=\"{}\" y=\"{}\"/>"
                               "</connection></connectionPointIn></variable>\n",
                               name, at, v, px, py, vx + kVarWidth, vy + kPin / 2);
      }
    }
    for (std::size_t k = 0; k < outs.size(); ++k)
      out_text += fmt::format("              <variable formalParameter=\"{}\"><connectionPointOut><relPosition x=\"{}\" "
                              "y=\"{}\"/></connectionPointOut></variable>\n",
                              outs[k], kBlockWidth, kPin * static_cast<double>(1 + k));
    body.blocks += fmt::format("          <block localId=\"{}\" width=\"{}\" height=\"{}\" typeName=\"{}\" "
                               "instanceName=\"{}\" executionOrderId=\"{}\"><position x=\"{}\" y=\"{}\"/>\n            <inputVariables>\n{}            </inputVariables>\n"
                               "            <inOutVariables/>\n            <outputVariables>\n{}            </outputVariables>\n"
                               "{}          </block>\n",
                               id, kBlockWidth, kPin * static_cast<double>(1 + std::max(ins.size(), outs.size())), type,
                               inst, ++body.seq, x, y, in_text, out_text,
                               comment.empty() ? std::string()
                                               : fmt::format("            <documentation><xhtml:p>{}</xhtml:p></documentation>\n",
                                                             html_escape(comment)));
    const std::string data =
        inst != original ? fmt::format("<addData><data name=\"urn:fbchart:name\" handleUnknown=\"discard\"><fbc:name value=\"{}\"/></data></addData>",
                                       html_escape(original))
                         : "";
    body.locals += fmt::format("            <variable name=\"{}\"><type><derived name=\"{}\"/></type>{}</variable>\n", inst,
                               type, data);
  }

  void out_var(Body& body, const Conn& from, const std::string& name, bool global) {
    if (global) body.externals.insert(name);
    const int id = body.next_id++;
    const auto [sx, sy] = output_point(body, from.key, from.formal);
    const double vx = 4 * kColumn, vy = kRow * id;
    body.vars_out += fmt::format("          <outVariable localId=\"{}\" width=\"{}\" height=\"{}\"><position x=\"{}\" "
                                 "y=\"{}\"/><connectionPointIn><relPosition x=\"0\" y=\"{}\"/>"
                                 "<connection refLocalId=\"{}\" formalParameter=\"{}\"><position x=\"{}\" y=\"{}\"/>"
                                 "<position x=\"{}\" y=\"{}\"/></connection></connectionPointIn>"
                                 "<expression>{}</expression></outVariable>\n",
                                 id, kVarWidth, kPin, vx, vy, kPin / 2, body.id.at(from.key), from.formal, vx,
                                 vy + kPin / 2, sx, sy, html_escape(name));
  }

  // The statements of chart k that run in group g (a sub-chart: all of its own), with their connectors.
  void statements(Body& body, int k, int g, std::set<std::string>& taken) {
    std::vector<NestedItem> items;
    if (nv_) {
      for (const auto& it : chart(k).sequence)
        if (it.chart ? group_of_chart(it.index) == g : c_.blocks[static_cast<std::size_t>(it.index)].group == g) items.push_back(it);
    } else {
      for (const int b : c_.groups[static_cast<std::size_t>(g)].blocks) items.push_back({false, b});
    }
    for (const auto& it : items) {
      const int key = it.chart ? -1 - it.index : it.index;
      body.id[key] = body.next_id++;
      body.row[key] = static_cast<int>(body.row.size());
    }
    for (const auto& it : items) {
      if (it.chart) {
        const NestedChart& sub = chart(it.index);
        std::vector<std::pair<std::string, Conn>> ins;
        std::vector<std::string> outs;
        for (const auto& f : sub.ifaces) {
          if (f.input && !f.via.empty())  // passed on from this chart's own input
            ins.push_back({f.name, {Conn::Kind::Expr, 0, {}, safe_name(f.via), false}});
          else if (f.input)
            ins.push_back({f.name, conn(f.from, f.type, k, g)});
          else
            outs.push_back(f.name);
        }
        const std::string inst = instance_name(taken, sub.name);
        block(body, -1 - it.index, fb_name(it.index), inst, sub.name, ins, outs);
        continue;
      }
      const PortBlock& b = c_.blocks[static_cast<std::size_t>(it.index)];
      std::vector<std::pair<std::string, Conn>> ins;
      std::vector<std::string> outs;
      for (std::size_t p = 0; p < b.type->pins.size(); ++p) {
        const PinSpec& ps = b.type->pins[p];
        if (ps.dir == PinDir::Out) {
          outs.emplace_back(pin_var(ps.name));
          continue;
        }
        Conn cn = conn(b.in[p], ps.type, k, g);
        if (nv_) {
          const Feed& f = nv_->feeds[static_cast<std::size_t>(it.index)][p];
          if (f.kind == Feed::Kind::Iface)
            cn = {Conn::Kind::Expr, 0, {}, safe_name(chart(f.chart).ifaces[static_cast<std::size_t>(f.iface)].name), false};
        }
        ins.push_back({pin_var(ps.name), cn});
      }
      // A body that integrates or differentiates reads its group's sampling time.
      if (const auto sb = st_body(b.type->name); sb && sb->uses_ta)
        ins.push_back({"TA_MS", {Conn::Kind::Expr, 0, {},
                                 iec_literal(static_cast<double>(c_.groups[static_cast<std::size_t>(b.group)].sampling_ns) * 1e-6,
                                             DataType::REAL),
                                 false}});
      const std::string local = nv_ ? nv_->local_name[static_cast<std::size_t>(it.index)] : b.dcc_name;
      block(body, it.index, fb_type(*b.type), instance_name(taken, local), local, ins, outs, b.comment);
    }
  }

  // The <externalVars> lists of a body: the parameters (constant globals) in one marked constant,
  // as IEC requires of an external that names a constant; none where a body names no global.
  std::string externals(const Body& body) const {
    std::string vars, constants;
    for (const auto& e : body.externals) {
      DataType t = DataType::REAL;
      for (const auto& [n, gt] : global_type_)
        if (safe_name(n) == e) t = gt;
      const bool constant = std::any_of(c_.params.begin(), c_.params.end(),
                                        [&](const auto& p) { return safe_name(p.dcc_name) == e; });
      (constant ? constants : vars) += "  " + variable("          ", Var{e, t, {}, {}, {}, nullptr, {}});
    }
    std::string out;
    if (!vars.empty()) out += "          <externalVars>\n" + vars + "          </externalVars>\n";
    if (!constants.empty()) out += "          <externalVars constant=\"true\">\n" + constants + "          </externalVars>\n";
    return out;
  }

  std::string program_pou(int gi) {
    const PortGroup& g = c_.groups[static_cast<std::size_t>(gi)];
    Body body;
    std::set<std::string> taken = globals_upper_;
    statements(body, 0, gi, taken);
    // Outputs of this group's statements that leave it: to another group, or to the interface.
    auto leaving = [&](int block, int p, const std::string& name) {
      const int w = nv_ ? child_toward(*nv_, chart_of(block), 0) : 0;
      if (w == 0) {
        out_var(body, {Conn::Kind::Wire, block, pin_var(pin(block, p).name), {}, false}, name, true);
        return;
      }
      const int i = output_iface(w, block, p);
      out_var(body, {Conn::Kind::Wire, -1 - w, chart(w).ifaces[static_cast<std::size_t>(i)].name, {}, false}, name, true);
    };
    for (const auto& [bp, name] : crossing_)
      if (c_.blocks[static_cast<std::size_t>(bp.first)].group == gi) leaving(bp.first, bp.second, name);
    for (const auto& o : c_.outputs)
      if (o.from.kind == Source::Kind::Block && c_.blocks[static_cast<std::size_t>(o.from.index)].group == gi)
        leaving(o.from.index, o.from.pin, safe_name(o.name));
    return fmt::format("      <pou name=\"{}_g{}\" pouType=\"program\">\n        <interface>\n"
                       "          <localVars>\n{}          </localVars>\n"
                       "{}        </interface>\n"
                       "        <body>\n          <FBD>\n{}{}{}          </FBD>\n        </body>\n"
                       "        <documentation><xhtml:p>Runtime group {} of chart {}: its blocks in run sequence "
                       "(executionOrderId), every {}.</xhtml:p></documentation>\n      </pou>\n",
                       c_.name, g.number, body.locals, externals(body), body.vars_in, body.blocks, body.vars_out, g.number,
                       c_.name, format_duration(g.sampling_ns));
  }

  // A sub-chart as a function block: its interface, its blocks and the sub-charts in it.
  std::string subchart_pou(int k) {
    const NestedChart& sc = chart(k);
    Body body;
    std::set<std::string> taken = globals_upper_;
    std::string ins, outs;
    for (const auto& f : sc.ifaces) {
      taken.insert(iec::upper(safe_name(f.name)));
      if (f.input) {
        // Unconnected, the input gives what the connector it is made on gives by default.
        const std::string init = iec_literal(pin(f.block, f.pin).init, f.type);
        ins += variable("            ", Var{f.name, f.type, f.unit, {}, f.doc, &init, {}});
      } else {
        outs += variable("            ", Var{f.name, f.type, f.unit, {}, f.doc, nullptr, {}});
      }
    }
    statements(body, k, group_of_chart(k), taken);
    for (const auto& f : sc.ifaces) {
      if (f.input) continue;
      if (f.via_chart >= 0)  // given on from a sub-chart inside
        out_var(body, {Conn::Kind::Wire, -1 - f.via_chart, f.via, {}, false}, safe_name(f.name), false);
      else if (body.id.count(f.block))
        out_var(body, {Conn::Kind::Wire, f.block, std::string(pin(f.block, f.pin).name), {}, false}, safe_name(f.name), false);
    }
    // Its parameters, read or not, so a re-import gives the sub-chart all it had.
    for (const auto& p : c_.params)
      if (p.name.rfind(sc.prefix, 0) == 0 && p.name.find('.', sc.prefix.size()) == std::string::npos)
        body.externals.insert(safe_name(p.dcc_name));
    const std::string instance = sc.prefix.substr(0, sc.prefix.size() - 1);
    return fmt::format("      <pou name=\"{}\" pouType=\"functionBlock\">\n        <interface>\n"
                       "          <inputVars>\n{}          </inputVars>\n          <outputVars>\n{}          </outputVars>\n"
                       "          <localVars>\n{}          </localVars>\n"
                       "{}        </interface>\n"
                       "        <body>\n          <FBD>\n{}{}{}          </FBD>\n        </body>\n        {}\n"
                       "        <documentation><xhtml:p>Sub-chart instance {} of chart {}.</xhtml:p></documentation>\n"
                       "      </pou>\n",
                       fb_name(k), ins, outs, body.locals, externals(body), body.vars_in, body.blocks, body.vars_out,
                       fbc_data("subchart", fmt::format("instance=\"{}\"", instance)), instance, c_.name);
  }

  std::string project(const std::string& pous) const {
    std::string tasks, inputs, outputs, signals, params;
    // IEC runs the task of higher priority (the lower number) first where two are due; fbchart runs
    // the faster group first, equal times by number: a task's priority is its group's place, from 1.
    std::vector<std::size_t> order(c_.groups.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    // (A bus-bound group's place: receive before, send after the others, CompiledChart's order.)
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const auto& x = c_.groups[a];
      const auto& y = c_.groups[b];
      if (bus_place(x.bus) != bus_place(y.bus)) return bus_place(x.bus) < bus_place(y.bus);
      return x.sampling_ns != y.sampling_ns ? x.sampling_ns < y.sampling_ns : x.number < y.number;
    });
    std::vector<std::size_t> priority(order.size());
    for (std::size_t k = 0; k < order.size(); ++k) priority[order[k]] = k + 1;
    for (std::size_t k = 0; k < c_.groups.size(); ++k) {
      const auto& g = c_.groups[k];
      tasks += fmt::format("          <task name=\"group{}\" interval=\"{}\" priority=\"{}\"><pouInstance name=\"g{}\" "
                           "typeName=\"{}_g{}\"/></task>\n",
                           g.number, iec_duration(g.sampling_ns), priority[k], g.number, c_.name, g.number);
    }
    for (const auto& i : c_.inputs) {
      const std::string v = iec_literal(i.initial, i.type);
      inputs += variable("            ", Var{i.name, i.type, i.unit, i.bico, i.doc, &v, {}});
    }
    for (const auto& o : c_.outputs) outputs += variable("            ", Var{o.name, o.type, o.unit, o.bico, o.doc, nullptr, {}});
    for (const auto& [bp, name] : crossing_) {
      const PinSpec& p = pin(bp.first, bp.second);
      signals += variable("            ", Var{name, p.type, std::string(p.unit), {}, {}, nullptr, {}});
    }
    for (const auto& p : c_.params) {
      const std::string v = iec_literal(p.value, p.type);
      Var var{p.dcc_name, p.type, p.unit, {}, p.doc, &v, {}};
      // Nested: a sub-chart's parameter says whose it is, so the import gives it back to its sub-chart.
      if (nv_ && p.name.find('.') != std::string::npos) var.qualified = p.name;
      params += variable("            ", var);
    }
    // creationDateTime is required; a fixed one keeps the export reproducible (byte-identical for one chart).
    return fmt::format(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<project xmlns=\"http://www.plcopen.org/xml/tc6_0201\" xmlns:xhtml=\"http://www.w3.org/1999/xhtml\" "
        "xmlns:fbc=\"urn:fbchart\">\n"
        "  <fileHeader companyName=\"fbchart\" productName=\"fbchart\" productVersion=\"{}\" "
        "creationDateTime=\"1970-01-01T00:00:00\" contentDescription=\"chart {} for DCC porting{}\"/>\n"
        "  <contentHeader name=\"{}\">\n{}    <coordinateInfo><fbd><scaling x=\"1\" y=\"1\"/></fbd><ld><scaling x=\"1\" "
        "y=\"1\"/></ld><sfc><scaling x=\"1\" y=\"1\"/></sfc></coordinateInfo>\n  </contentHeader>\n"
        "  <types>\n    <dataTypes/>\n    <pous>\n{}    </pous>\n  </types>\n"
        "  <instances>\n    <configurations>\n      <configuration name=\"drive\">\n        <resource name=\"dcc\">\n{}"
        "{}{}{}{}"
        "          {}\n        </resource>\n      </configuration>\n    </configurations>\n  </instances>\n</project>\n",
        FBCHART_VERSION, c_.name, nv_ ? ", sub-charts as function blocks" : "",
        c_.name, c_.doc.empty() ? std::string() : fmt::format("    <Comment>{}</Comment>\n", html_escape(c_.doc)), pous,
        tasks, global_list("inputs", inputs, false), global_list("outputs", outputs, false),
        global_list("signals", signals, false), global_list("parameters", params, true),
        fbc_data("baseClock", fmt::format("ns=\"{}\"", c_.base_clock_ns)));
  }

  // A <globalVars> list; none where it would be empty (matiec refuses an empty VAR_GLOBAL).
  static std::string global_list(const char* name, const std::string& vars, bool constant) {
    if (vars.empty()) return {};
    return fmt::format("          <globalVars name=\"{}\"{}>\n{}          </globalVars>\n", name,
                       constant ? " constant=\"true\"" : "", vars);
  }

  const PortChart& c_;
  const NestedView* nv_;
  std::map<std::pair<int, int>, std::string> crossing_;
  std::vector<std::string> case_clashes_;

 public:
  // The chart's global names that only their case tells apart, for the export's note.
  std::string case_note() const {
    if (case_clashes_.empty()) return {};
    return fmt::format("names an IEC tool reads as one variable (IEC 61131-3 names ignore case): {}; rename one of each",
                       fmt::join(case_clashes_, ", "));
  }

 private:
  std::map<std::string, DataType> global_type_;
  std::set<std::string> globals_upper_;
  std::map<std::string, const BlockType*> types_;
};

}  // namespace

std::string plcopen_export(const PortChart& c, const ChartDoc* doc, std::string* note) {
  std::string why;
  if (doc) {
    Diagnostics d;
    const auto nv = make_nested(c, *doc, d, /*function_blocks=*/true);
    if (nv) {
      // A function block runs in one task: every sub-chart's blocks must share a group.
      for (std::size_t k = 1; k < nv->charts.size() && why.empty(); ++k)
        if (chart_groups(c, *nv, static_cast<int>(k)).size() != 1)
          why = "sub-charts flattened: one of them runs in more than one runtime group";
      // A signal from inside a sub-chart into another group must leave it through its interface.
      for (const auto& b : c.blocks)
        for (std::size_t p = 0; p < b.in.size() && why.empty(); ++p) {
          const Source& s = b.in[p];
          if (b.type->pins[p].dir != PinDir::In || s.kind != Source::Kind::Block ||
              c.blocks[static_cast<std::size_t>(s.index)].group == b.group)
            continue;
          const int w = child_toward(*nv, nv->chart_of[static_cast<std::size_t>(s.index)], 0);
          if (w == 0) continue;
          const auto& f = nv->charts[static_cast<std::size_t>(w)].ifaces;
          if (std::none_of(f.begin(), f.end(), [&](const NestedIface& i) { return !i.input && i.block == s.index && i.pin == s.pin; }))
            why = fmt::format("sub-charts flattened: {} leaves its sub-chart into another group through no output of it",
                              c.blocks[static_cast<std::size_t>(s.index)].name);
        }
      if (why.empty() && nv->charts.size() > 1) {
        Exporter e(c, &*nv);
        if (note) *note = e.case_note();
        return e.run();
      }
    } else {
      why = "sub-charts flattened, as they cannot be rebuilt nested: " +
            (d.all().empty() ? std::string("their run sequence interleaves") : d.all()[0].message);
    }
  }
  Exporter e(c, nullptr);
  const std::string clashes = e.case_note();
  if (note) *note = why.empty() ? clashes : clashes.empty() ? why : why + "; " + clashes;
  return e.run();
}

}  // namespace fbc::port
