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
#include <map>
#include <set>

#include "engine/units.hpp"
#include "runtime/io/format.hpp"
#include "runtime/port/document.hpp"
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

std::string iec_duration(std::int64_t ns) {
  if (ns % 1'000'000 == 0) return fmt::format("T#{}ms", ns / 1'000'000);
  if (ns % 1'000 == 0) return fmt::format("T#{}us", ns / 1'000);
  return fmt::format("T#{}ns", ns);
}

std::string fbc_data(const std::string& what, const std::string& attrs) {
  return fmt::format("<addData><data name=\"urn:fbchart:{}\" handleUnknown=\"discard\"><fbc:{} {}/></data></addData>",
                     what, what, attrs);
}

// IEC identifiers are case-insensitive: a name that is a keyword, a type or a standard function
// in any case is taken, and gets a suffix (the original travels in addData).
bool reserved(const std::string& name) {
  std::string u = name;
  for (auto& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  static const std::set<std::string> kWords = {
      "ABS",      "ACOS",      "ACTION",   "ADD",      "AND",     "ANY",      "ARRAY",     "ASIN",    "AT",
      "ATAN",     "BOOL",      "BY",       "BYTE",     "CASE",    "CONFIGURATION", "CONSTANT", "COS", "CTD",
      "CTU",      "CTUD",      "DATE",     "DINT",     "DIV",     "DO",       "DT",        "DWORD",   "ELSE",
      "ELSIF",    "END",       "EQ",       "EXIT",     "EXP",     "EXPT",     "FALSE",     "FOR",     "FUNCTION",
      "F_TRIG",   "GE",        "GT",       "IF",       "INT",     "LE",       "LIMIT",     "LINT",    "LN",
      "LOG",      "LREAL",     "LT",       "LWORD",    "MAX",     "MIN",      "MOD",       "MOVE",    "MUL",
      "MUX",      "NE",        "NOT",      "OF",       "OR",      "PROGRAM",  "REAL",      "REPEAT",  "RESOURCE",
      "RETURN",   "RS",        "R_TRIG",   "SEL",      "SIN",     "SINT",     "SQRT",      "SR",      "STEP",
      "STRING",   "SUB",       "TAN",      "TASK",     "THEN",    "TIME",     "TO",        "TOD",     "TOF",
      "TON",      "TP",        "TRUE",     "TRUNC",    "TYPE",    "UDINT",    "UINT",      "ULINT",   "UNTIL",
      "USINT",    "VAR",       "WHILE",    "WITH",     "WORD",    "XOR",      "WSTRING",   "TRANSITION"};
  return kWords.count(u) > 0 || u.rfind("END_", 0) == 0 || u.rfind("VAR_", 0) == 0;
}

std::string safe_name(const std::string& name) { return reserved(name) ? name + "_" : name; }

std::string fb_type(const BlockType& t) { return fmt::format("DCC_{}", t.name); }

struct Var {
  std::string name;
  DataType type = DataType::REAL;
  std::string unit, bico, doc;
  const std::string* initial = nullptr;
};

std::string variable(const std::string& indent, const Var& v) {
  const std::string name = safe_name(v.name);
  std::string s = fmt::format("{}<variable name=\"{}\"><type><{}/></type>", indent, html_escape(name), type_name(v.type));
  if (v.initial) s += fmt::format("<initialValue><simpleValue value=\"{}\"/></initialValue>", html_escape(*v.initial));
  std::string data;
  if (!v.unit.empty()) data += fmt::format("<data name=\"urn:fbchart:unit\" handleUnknown=\"discard\"><fbc:unit value=\"{}\"/></data>", html_escape(v.unit));
  if (!v.bico.empty()) data += fmt::format("<data name=\"urn:fbchart:bico\" handleUnknown=\"discard\"><fbc:bico value=\"{}\"/></data>", html_escape(v.bico));
  if (name != v.name) data += fmt::format("<data name=\"urn:fbchart:name\" handleUnknown=\"discard\"><fbc:name value=\"{}\"/></data>", html_escape(v.name));
  if (!data.empty()) s += "<addData>" + data + "</addData>";
  if (!v.doc.empty()) s += fmt::format("<documentation><xhtml:p>{}</xhtml:p></documentation>", html_escape(v.doc));
  return s + "</variable>\n";
}

std::string signal_global(const PortChart& c, int block, int pin) {
  const PortBlock& b = c.blocks[static_cast<std::size_t>(block)];
  return fmt::format("{}_{}", b.dcc_name, b.type->pins[static_cast<std::size_t>(pin)].name);
}

// The function block type a DCC block type is declared as: its connectors, their defaults and units.
std::string dcc_type_pou(const BlockType& t) {
  std::string ins, outs;
  for (const auto& p : t.pins) {
    Var v{std::string(p.name), p.type, std::string(p.unit), {}, std::string(p.doc), nullptr};
    if (p.dir == PinDir::In) {
      const std::string init = iec_literal(p.init, p.type);
      v.initial = &init;
      ins += variable("            ", v);
    } else {
      outs += variable("            ", v);
    }
  }
  return fmt::format("      <pou name=\"{}\" pouType=\"functionBlock\">\n        <interface>\n"
                     "          <inputVars>\n{}          </inputVars>\n          <outputVars>\n{}          </outputVars>\n"
                     "        </interface>\n        {}\n"
                     "        <documentation><xhtml:p>DCC free block {}: {}. Its algorithm is DCC's; fbchart's "
                     "docs/blocks.md states it. Declared without a body: a tool that runs it needs the block's own "
                     "implementation.</xhtml:p></documentation>\n      </pou>\n",
                     fb_type(t), ins, outs, fbc_data("dccType", fmt::format("name=\"{}\"", t.name)), t.name,
                     html_escape(std::string(t.summary)));
}

}  // namespace

std::string plcopen_export(const PortChart& c) {
  // Block outputs read by another group: global variables written by an outVariable.
  std::map<std::pair<int, int>, std::string> crossing;
  for (const auto& b : c.blocks)
    for (std::size_t k = 0; k < b.in.size(); ++k)
      if (b.type->pins[k].dir == PinDir::In && b.in[k].kind == Source::Kind::Block &&
          c.blocks[static_cast<std::size_t>(b.in[k].index)].group != b.group)
        crossing[{b.in[k].index, b.in[k].pin}] = signal_global(c, b.in[k].index, b.in[k].pin);

  std::map<std::string, const BlockType*> types;
  for (const auto& b : c.blocks) types[std::string(b.type->name)] = b.type;

  // Every global's type, for the externalVars of the programs that use it.
  std::map<std::string, DataType> global_type;
  for (const auto& p : c.params) global_type[p.dcc_name] = p.type;
  for (const auto& i : c.inputs) global_type[i.name] = i.type;
  for (const auto& o : c.outputs) global_type[o.name] = o.type;
  for (const auto& [bp, name] : crossing)
    global_type[name] = c.blocks[static_cast<std::size_t>(bp.first)].type->pins[static_cast<std::size_t>(bp.second)].type;

  // IEC names are case-insensitive and one POU sees its instances and the globals in one scope: an
  // instance that would meet a global, a keyword or another instance gets a suffix.
  auto upper = [](std::string s) {
    for (auto& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    return s;
  };
  std::set<std::string> taken;
  for (const auto& [n, t] : global_type) taken.insert(upper(safe_name(n)));
  std::vector<std::string> instance(c.blocks.size());
  for (std::size_t k = 0; k < c.blocks.size(); ++k) {
    std::string n = safe_name(c.blocks[k].dcc_name);
    while (taken.count(upper(n))) n += "_";
    taken.insert(upper(n));
    instance[k] = n;
  }

  std::string pous;
  for (const auto& [name, t] : types) pous += dcc_type_pou(*t);
  for (std::size_t gi = 0; gi < c.groups.size(); ++gi) {
    const PortGroup& g = c.groups[gi];
    std::string body, vars_in, vars_out, locals;
    std::set<std::string> externals;
    std::map<int, int> local_id;  // block -> localId
    int next_id = 1;
    for (const int bi : g.blocks) local_id[bi] = next_id++;
    int row = 0;
    for (const int bi : g.blocks) {
      const PortBlock& b = c.blocks[static_cast<std::size_t>(bi)];
      const std::string& inst = instance[static_cast<std::size_t>(bi)];
      std::string data = inst != b.dcc_name ? fmt::format("<addData><data name=\"urn:fbchart:name\" handleUnknown=\"discard\"><fbc:name value=\"{}\"/></data></addData>", b.dcc_name) : "";
      locals += fmt::format("            <variable name=\"{}\"><type><derived name=\"{}\"/></type>{}</variable>\n", inst,
                            fb_type(*b.type), data);
      const double x = 2 * kColumn, y = kRow * (1 + 3 * row++);
      std::string ins, outs;
      int in_row = 0;
      for (std::size_t k = 0; k < b.type->pins.size(); ++k) {
        const PinSpec& p = b.type->pins[k];
        const std::string pin(p.name);
        if (p.dir == PinDir::Out) {
          outs += fmt::format("              <variable formalParameter=\"{}\"><connectionPointOut/></variable>\n", pin);
          continue;
        }
        const Source& s = b.in[k];
        std::string expr;
        switch (s.kind) {
          case Source::Kind::Default: break;
          case Source::Kind::Constant: expr = iec_literal(s.value, p.type); break;
          case Source::Kind::Param: expr = safe_name(c.params[static_cast<std::size_t>(s.index)].dcc_name); break;
          case Source::Kind::Input: expr = safe_name(c.inputs[static_cast<std::size_t>(s.index)].name); break;
          case Source::Kind::Block:
            if (c.blocks[static_cast<std::size_t>(s.index)].group != b.group) expr = crossing[{s.index, s.pin}];
            break;
        }
        if (s.kind == Source::Kind::Block && expr.empty()) {
          ins += fmt::format("              <variable formalParameter=\"{}\"><connectionPointIn><connection "
                             "refLocalId=\"{}\" formalParameter=\"{}\"/></connectionPointIn></variable>\n",
                             pin, local_id[s.index],
                             c.blocks[static_cast<std::size_t>(s.index)].type->pins[static_cast<std::size_t>(s.pin)].name);
          continue;
        }
        if (expr.empty()) {  // left at the block's default
          ins += fmt::format("              <variable formalParameter=\"{}\"><connectionPointIn/></variable>\n", pin);
          continue;
        }
        if (s.kind != Source::Kind::Constant) externals.insert(expr);
        const int id = next_id++;
        vars_in += fmt::format("          <inVariable localId=\"{}\"><position x=\"{}\" y=\"{}\"/><connectionPointOut/>"
                               "<expression>{}</expression></inVariable>\n",
                               id, x - kColumn, y + kRow * 0.5 * in_row++, html_escape(expr));
        ins += fmt::format("              <variable formalParameter=\"{}\"><connectionPointIn><connection "
                           "refLocalId=\"{}\"/></connectionPointIn></variable>\n",
                           pin, id);
      }
      body += fmt::format("          <block localId=\"{}\" typeName=\"{}\" instanceName=\"{}\" executionOrderId=\"{}\">"
                          "<position x=\"{}\" y=\"{}\"/>\n            <inputVariables>\n{}            </inputVariables>\n"
                          "            <inOutVariables/>\n            <outputVariables>\n{}            </outputVariables>\n"
                          "          </block>\n",
                          local_id[bi], fb_type(*b.type), inst, b.seq, x, y, ins, outs);
    }
    // Outputs of this group's blocks that leave it: to another group, or to the interface.
    auto out_var = [&](int block, int pin, const std::string& name) {
      externals.insert(name);
      const int id = next_id++;
      vars_out += fmt::format("          <outVariable localId=\"{}\"><position x=\"{}\" y=\"{}\"/><connectionPointIn>"
                              "<connection refLocalId=\"{}\" formalParameter=\"{}\"/></connectionPointIn>"
                              "<expression>{}</expression></outVariable>\n",
                              id, 4 * kColumn, kRow * id, local_id[block],
                              c.blocks[static_cast<std::size_t>(block)].type->pins[static_cast<std::size_t>(pin)].name,
                              html_escape(name));
    };
    for (const auto& [bp, name] : crossing)
      if (c.blocks[static_cast<std::size_t>(bp.first)].group == static_cast<int>(gi)) out_var(bp.first, bp.second, name);
    for (const auto& o : c.outputs)
      if (o.from.kind == Source::Kind::Block && c.blocks[static_cast<std::size_t>(o.from.index)].group == static_cast<int>(gi))
        out_var(o.from.index, o.from.pin, safe_name(o.name));
    std::string ext;
    for (const auto& e : externals) {
      DataType t = DataType::REAL;
      for (const auto& [n, gt] : global_type)
        if (safe_name(n) == e) t = gt;
      ext += "  " + variable("          ", Var{e, t, {}, {}, {}, nullptr});
    }
    pous += fmt::format("      <pou name=\"{}_g{}\" pouType=\"program\">\n        <interface>\n"
                        "          <localVars>\n{}          </localVars>\n"
                        "          <externalVars>\n{}          </externalVars>\n        </interface>\n"
                        "        <body>\n          <FBD>\n{}{}{}          </FBD>\n        </body>\n"
                        "        <documentation><xhtml:p>Runtime group {} of chart {}: its blocks in run sequence "
                        "(executionOrderId), every {}.</xhtml:p></documentation>\n      </pou>\n",
                        c.name, g.number, locals, ext, vars_in, body, vars_out, g.number, c.name,
                        format_duration(g.sampling_ns));
  }

  std::string tasks, inputs, outputs, signals, params;
  for (const auto& g : c.groups)
    tasks += fmt::format("          <task name=\"group{}\" interval=\"{}\" priority=\"{}\"><pouInstance name=\"g{}\" "
                         "typeName=\"{}_g{}\"/></task>\n",
                         g.number, iec_duration(g.sampling_ns), g.number, g.number, c.name, g.number);
  for (const auto& i : c.inputs) {
    const std::string v = iec_literal(i.initial, i.type);
    inputs += variable("            ", Var{i.name, i.type, i.unit, i.bico, i.doc, &v});
  }
  for (const auto& o : c.outputs) outputs += variable("            ", Var{o.name, o.type, o.unit, o.bico, o.doc, nullptr});
  for (const auto& [bp, name] : crossing) {
    const PinSpec& p = c.blocks[static_cast<std::size_t>(bp.first)].type->pins[static_cast<std::size_t>(bp.second)];
    signals += variable("            ", Var{name, p.type, std::string(p.unit), {}, {}, nullptr});
  }
  for (const auto& p : c.params) {
    const std::string v = iec_literal(p.value, p.type);
    params += variable("            ", Var{p.dcc_name, p.type, p.unit, {}, p.doc, &v});
  }
  // creationDateTime is required; a fixed one keeps the export reproducible (byte-identical for one chart).
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<project xmlns=\"http://www.plcopen.org/xml/tc6_0201\" xmlns:xhtml=\"http://www.w3.org/1999/xhtml\" "
      "xmlns:fbc=\"urn:fbchart\">\n"
      "  <fileHeader companyName=\"fbchart\" productName=\"fbchart\" productVersion=\"{}\" "
      "creationDateTime=\"1970-01-01T00:00:00\" contentDescription=\"chart {} for DCC porting\"/>\n"
      "  <contentHeader name=\"{}\">\n    <coordinateInfo><fbd><scaling x=\"1\" y=\"1\"/></fbd><ld><scaling x=\"1\" "
      "y=\"1\"/></ld><sfc><scaling x=\"1\" y=\"1\"/></sfc></coordinateInfo>\n  </contentHeader>\n"
      "  <types>\n    <dataTypes/>\n    <pous>\n{}    </pous>\n  </types>\n"
      "  <instances>\n    <configurations>\n      <configuration name=\"drive\">\n        <resource name=\"dcc\">\n{}"
      "          <globalVars name=\"inputs\">\n{}          </globalVars>\n"
      "          <globalVars name=\"outputs\">\n{}          </globalVars>\n"
      "          <globalVars name=\"signals\">\n{}          </globalVars>\n"
      "          <globalVars name=\"parameters\" constant=\"true\">\n{}          </globalVars>\n"
      "          {}\n        </resource>\n      </configuration>\n    </configurations>\n  </instances>\n</project>\n",
      FBCHART_VERSION, c.name, c.name, pous, tasks, inputs, outputs, signals, params,
      fbc_data("baseClock", fmt::format("ns=\"{}\"", c.base_clock_ns)));
}

}  // namespace fbc::port
