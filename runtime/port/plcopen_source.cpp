// PLCopen reading: the XML tree into plc::Project, with no mapping yet.
#include "runtime/port/plcopen_source.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <pugixml.hpp>

#include "runtime/port/plcopen_iec.hpp"

namespace fbc::port::plc {

const Var* Pou::var(std::string_view n) const {
  for (const auto& v : vars)
    if (v.name == n) return &v;
  return nullptr;
}

const Pou* Project::pou(std::string_view n) const {
  for (const auto& p : pous)
    if (p.name == n) return &p;
  return nullptr;
}

namespace {

// An element's name without a namespace prefix: files written with "ppx:" read like the others.
std::string_view local(const pugi::xml_node& n) {
  std::string_view s = n.name();
  const auto c = s.find(':');
  return c == std::string_view::npos ? s : s.substr(c + 1);
}

pugi::xml_node child(const pugi::xml_node& n, std::string_view name) {
  for (const auto& c : n.children())
    if (local(c) == name) return c;
  return {};
}

std::vector<pugi::xml_node> children(const pugi::xml_node& n, std::string_view name) {
  std::vector<pugi::xml_node> v;
  for (const auto& c : n.children())
    if (local(c) == name) v.push_back(c);
  return v;
}

std::string all_text(const pugi::xml_node& n) {
  std::string s;
  for (const auto& c : n.children()) s += c.type() == pugi::node_element ? all_text(c) : std::string(c.value());
  return s;
}

struct Reader {
  std::string_view text;
  std::string path;
  Diagnostics& d;
  std::vector<std::size_t> line_starts{0};
  Project p;

  SourceLoc at_offset(std::ptrdiff_t off) const {
    SourceLoc l{intern_file_name(path), 0, 0};
    if (off < 0) return l;
    const auto it = std::upper_bound(line_starts.begin(), line_starts.end(), static_cast<std::size_t>(off));
    l.line = static_cast<int>(it - line_starts.begin());
    // offset_debug points at the name after '<': the column of the '<' itself is the one a user sees.
    l.column = std::max(1, static_cast<int>(static_cast<std::size_t>(off) - line_starts[static_cast<std::size_t>(l.line - 1)]));
    return l;
  }
  SourceLoc at(const pugi::xml_node& n) const { return at_offset(n.offset_debug()); }

  // The editor data of Beremiz, OpenPLC Editor and CODESYS: layout and project structure, which
  // mean nothing to the program's behaviour. CODESYS's attributes are pragmas and do mean something.
  static bool editor_data(std::string_view name) {
    if (name.find("3s-software.com") != std::string_view::npos)
      return name.find("/attributes") == std::string_view::npos;
    return name.rfind("http://www.beremiz.org", 0) == 0 || name.rfind("http://www.openplcproject.com", 0) == 0 ||
           name.rfind("http://www.plcopen.org/xml/tc6_0201/", 0) == 0;
  }

  // Reads fbchart's own addData into `fbc` (what -> attribute value) and records every other.
  void add_data(const pugi::xml_node& owner, std::map<std::string, std::string>* fbc) {
    for (const auto& ad : children(owner, "addData"))
      for (const auto& data : children(ad, "data")) {
        const std::string name = data.attribute("name").value();
        if (name.rfind("urn:fbchart:", 0) == 0) {
          if (fbc) {
            const auto e = data.first_child();
            for (const auto& a : e.attributes()) (*fbc)[name.substr(12) + "." + a.name()] = a.value();
          }
          continue;
        }
        if (editor_data(name)) continue;
        p.unknown.push_back({fmt::format("addData '{}'", name),
                             std::string_view(data.attribute("handleUnknown").value()) == "discard", at(data)});
      }
  }

  static std::string documentation(const pugi::xml_node& n) {
    const auto doc = child(n, "documentation");
    if (!doc) return {};
    std::string s = doc.text().get();
    for (const auto& c : doc.children()) s += c.text().get();
    return one_line(s);
  }

  // One line: a doc= attribute, and no markup.
  static std::string one_line(const std::string& s) {
    std::string out;
    bool space = false;
    for (const char ch : s) {
      if (ch == '\n' || ch == '\r' || ch == '\t' || ch == ' ') {
        space = !out.empty();
        continue;
      }
      if (space) out += ' ';
      space = false;
      out += ch;
    }
    return out;
  }

  void read_type(const pugi::xml_node& type, Var& v) {
    const auto t = type.first_child();
    const std::string_view n = local(t);
    if (n == "derived") {
      v.type = t.attribute("name").value();
      v.derived = true;
      // A <dataTypes> name is no function block: its base type, through aliases of aliases.
      for (int depth = 0; depth < 16; ++depth) {
        const auto it = p.data_types.find(iec::upper(v.type));
        if (it == p.data_types.end()) break;
        if (v.alias.empty()) {
          v.alias = it->second.name;
          v.library = it->second.library;
        }
        v.derived = false;
        if (v.initial.empty()) v.initial = it->second.initial;  // the nearest declaration's initial value
        if (v.range_lower.empty() && !it->second.lower.empty())
          v.range_lower = it->second.lower, v.range_upper = it->second.upper;
        if (it->second.base == "enum") {
          v.type = "INT";  // as matiec's C enum, numbered in declaration order
          v.enumeration = it->second.name;
          v.enum_values = it->second.values;
          break;
        }
        if (it->second.elementary) {
          v.type = it->second.base;
          break;
        }
        if (!p.data_types.count(iec::upper(it->second.base)) && it->second.base != it->second.name) {
          const bool kind = it->second.base == "array" || it->second.base == "struct" || it->second.base == "enum" ||
                            it->second.base == "pointer";
          v.type = it->second.base;
          v.array_or_struct = kind;
          v.derived = !kind && it->second.base != "string" && it->second.base != "wstring";
          break;
        }
        v.type = it->second.base;
      }
    } else if (n == "subrangeSigned" || n == "subrangeUnsigned") {
      read_range(t, v.range_lower, v.range_upper);
      v.type = std::string(local(child(t, "baseType").first_child()));
    } else if (n == "enum") {
      v.type = "INT";
      v.enumeration = "(anonymous)";
      v.enum_values = enum_values(t);
    } else if (n == "array" || n == "struct" || n == "pointer") {
      v.type = std::string(n);
      v.array_or_struct = true;
    } else if (n == "string" || n == "wstring") {
      v.type = n == "string" ? "STRING" : "WSTRING";
    } else {
      v.type = std::string(n);
    }
  }

  static void read_range(const pugi::xml_node& subrange, std::string& lower, std::string& upper) {
    const auto r = child(subrange, "range");
    lower = r.attribute("lower").value();
    upper = r.attribute("upper").value();
  }

  // An enumeration's names, numbered from 0 in their order; a value= (CODESYS) sets a name's number
  // and the next ones count on from it.
  static std::vector<std::pair<std::string, std::int64_t>> enum_values(const pugi::xml_node& e) {
    std::vector<std::pair<std::string, std::int64_t>> out;
    std::int64_t next = 0;
    for (const auto& v : children(child(e, "values"), "value")) {
      if (const char* given = v.attribute("value").value(); *given) {
        char* end = nullptr;
        const long long n = std::strtoll(given, &end, 10);
        if (end && *end == '\0') next = n;
      }
      out.emplace_back(v.attribute("name").value(), next++);
    }
    return out;
  }

  static std::string initial_value(const pugi::xml_node& var) {
    const auto iv = child(var, "initialValue");
    if (!iv) return {};
    if (const auto s = child(iv, "simpleValue")) return s.attribute("value").value();
    return "(structured)";
  }

  void read_vars(const pugi::xml_node& list, VarKind kind, std::vector<Var>& out) {
    const bool constant = list.attribute("constant").as_bool();
    for (const auto& v : children(list, "variable")) {
      Var x;
      x.name = v.attribute("name").value();
      x.address = v.attribute("address").value();
      x.kind = kind;
      x.constant = constant;
      x.loc = at(v);
      read_type(child(v, "type"), x);
      if (const std::string own = initial_value(v); !own.empty()) x.initial = own;
      x.doc = documentation(v);
      std::map<std::string, std::string> fbc;
      add_data(v, &fbc);
      x.unit = fbc["unit.value"];
      x.bico = fbc["bico.value"];
      x.original = fbc["name.value"];
      x.qualified = fbc["qualified.value"];
      out.push_back(std::move(x));
    }
  }

  Point read_point_in(const pugi::xml_node& owner) {
    Point pt;
    pt.loc = at(owner);
    const auto cp = child(owner, "connectionPointIn");
    if (!cp) return pt;
    pt.has_point = true;
    for (const auto& c : children(cp, "connection"))
      pt.links.push_back({c.attribute("refLocalId").value(), c.attribute("formalParameter").value(), at(c)});
    return pt;
  }

  std::vector<Point> read_pins(const pugi::xml_node& list, bool input) {
    std::vector<Point> pins;
    for (const auto& v : children(list, "variable")) {
      Point pt = input ? read_point_in(v) : Point{};
      if (!input) {
        pt.has_point = static_cast<bool>(child(v, "connectionPointOut"));
        pt.loc = at(v);
      }
      pt.formal = v.attribute("formalParameter").value();
      pt.negated = v.attribute("negated").as_bool();
      pt.edge = v.attribute("edge").value();
      if (pt.edge == "none") pt.edge.clear();
      pt.storage = v.attribute("storage").value();
      if (pt.storage == "none") pt.storage.clear();
      pins.push_back(std::move(pt));
    }
    return pins;
  }

  void read_fbd(const pugi::xml_node& fbd, Pou& pou) {
    std::size_t order = 0;
    for (const auto& e : fbd.children()) {
      if (e.type() != pugi::node_element) continue;
      Elem x;
      x.tag = std::string(local(e));
      x.loc = at(e);
      x.order = order++;
      x.id = e.attribute("localId").value();
      if (const auto a = e.attribute("executionOrderId")) x.exec_order = a.as_llong();
      x.expression = child(e, "expression").text().get();
      x.negated = e.attribute("negated").as_bool();
      for (const char* a : {"negated", "edge", "storage", "negatedIn", "edgeIn", "storageIn", "negatedOut", "edgeOut",
                            "storageOut"})
        if (const auto at = e.attribute(a); at && x.modifier.empty() && std::string_view(at.value()) != "none" &&
                                            std::string_view(at.value()) != "false" && std::string_view(at.value()) != "0")
          x.modifier = fmt::format("{}=\"{}\"", a, at.value());
      x.name = e.attribute("name").value();
      if (const auto pos = child(e, "position")) x.x = pos.attribute("x").as_double(), x.y = pos.attribute("y").as_double();
      if (x.tag == "block") {
        x.kind = ElemKind::Block;
        x.type_name = e.attribute("typeName").value();
        x.instance = e.attribute("instanceName").value();
        x.inputs = read_pins(child(e, "inputVariables"), true);
        x.inouts = read_pins(child(e, "inOutVariables"), true);
        x.outputs = read_pins(child(e, "outputVariables"), false);
        x.doc = documentation(e);
      } else if (x.tag == "inVariable") {
        x.kind = ElemKind::InVariable;
      } else if (x.tag == "outVariable") {
        x.kind = ElemKind::OutVariable;
        x.in = read_point_in(e);
      } else if (x.tag == "inOutVariable") {
        x.kind = ElemKind::InOutVariable;
        x.in = read_point_in(e);
      } else if (x.tag == "connector") {
        x.kind = ElemKind::Connector;
        x.in = read_point_in(e);
      } else if (x.tag == "continuation") {
        x.kind = ElemKind::Continuation;
      } else if (x.tag == "comment" || x.tag == "addData" || x.tag == "documentation" || x.tag == "vendorElement") {
        x.kind = ElemKind::Comment;
        if (x.tag == "addData") add_data(fbd, nullptr);
      }
      if (x.kind != ElemKind::Comment || x.tag == "vendorElement") add_data(e, nullptr);
      pou.elems.push_back(std::move(x));
    }
  }

  void read_interface(const pugi::xml_node& iface, std::vector<Var>& vars) {
    static const std::pair<std::string_view, VarKind> kKinds[] = {
        {"inputVars", VarKind::Input},   {"outputVars", VarKind::Output}, {"inOutVars", VarKind::InOut},
        {"localVars", VarKind::Local},   {"tempVars", VarKind::Temp},     {"externalVars", VarKind::External},
        {"globalVars", VarKind::Global}, {"accessVars", VarKind::Access}};
    for (const auto& list : iface.children()) {
      const std::string_view n = local(list);
      for (const auto& [name, kind] : kKinds)
        if (n == name) read_vars(list, kind, vars);
    }
  }

  void read_pou(const pugi::xml_node& e) {
    Pou pou;
    pou.name = e.attribute("name").value();
    pou.loc = at(e);
    const std::string_view kind = e.attribute("pouType").value();
    pou.kind = kind == "program" ? PouKind::Program : kind == "function" ? PouKind::Function : PouKind::FunctionBlock;
    pou.doc = documentation(e);
    read_interface(child(e, "interface"), pou.vars);
    std::map<std::string, std::string> fbc;
    add_data(e, &fbc);
    pou.dcc_type = fbc["dccType.name"];
    pou.instance = fbc["subchart.instance"];
    if (const auto body = child(e, "body")) {
      pou.body_loc = at(body);
      for (const auto& b : body.children()) {
        if (b.type() != pugi::node_element || local(b) == "documentation" || local(b) == "addData") continue;
        pou.body = std::string(local(b));
        pou.body_loc = at(b);
        if (pou.body == "FBD") read_fbd(b, pou);
        break;
      }
      // CODESYS keeps a CFC body in addData beside an empty ST: its elements are FBD's, numbered.
      for (const auto& ad : children(body, "addData"))
        for (const auto& data : children(ad, "data"))
          if (std::string_view(data.attribute("name").value()).find("/plcopenxml/cfc") != std::string_view::npos)
            if (const auto cfc = child(data, "CFC"); cfc && pou.body == "ST" && all_text(child(body, "ST")).find_first_not_of(" \t\r\n") == std::string::npos) {
              pou.body = "FBD";
              pou.cfc = true;
              pou.body_loc = at(cfc);
              read_fbd(cfc, pou);
            }
    }
    // CODESYS writes actions and methods as further bodies; they are code fbchart cannot map.
    for (const auto& acts : children(e, "actions"))
      for (const auto& a : children(acts, "action"))
        p.unknown.push_back({fmt::format("action '{}' of POU '{}'", a.attribute("name").value(), pou.name), false, at(a)});
    p.pous.push_back(std::move(pou));
  }

  void read_resource(const pugi::xml_node& r) {
    for (const auto& gv : children(r, "globalVars")) {
      const std::size_t first = p.globals.size();
      read_vars(gv, VarKind::Global, p.globals);
      for (std::size_t k = first; k < p.globals.size(); ++k) p.global_list[p.globals[k].name] = gv.attribute("name").value();
    }
    for (const auto& t : children(r, "task")) {
      Task task;
      task.name = t.attribute("name").value();
      task.interval = t.attribute("interval").value();
      task.single = t.attribute("single").value();
      task.priority = t.attribute("priority").as_int();
      task.loc = at(t);
      // CODESYS writes a program's instance with typeName="": its name is the program's.
      for (const auto& i : children(t, "pouInstance"))
        task.instances.push_back({i.attribute("name").value(), *i.attribute("typeName").value()
                                                                   ? i.attribute("typeName").value()
                                                                   : i.attribute("name").value()});
      p.tasks.push_back(std::move(task));
    }
    // Program instances outside any task (pouInstance directly in the resource) run in no task.
    for (const auto& i : children(r, "pouInstance")) {
      Task task;
      task.name = "";
      task.loc = at(i);
      task.instances.push_back({i.attribute("name").value(), i.attribute("typeName").value()});
      p.tasks.push_back(std::move(task));
    }
    std::map<std::string, std::string> fbc;
    add_data(r, &fbc);
    if (const auto it = fbc.find("baseClock.ns"); it != fbc.end()) p.base_clock_ns = std::atoll(it->second.c_str());
    // CODESYS, exporting a device, keeps its application's POUs in the resource's addData.
    for (const auto& ad : children(r, "addData"))
      for (const auto& data : children(ad, "data"))
        if (std::string_view(data.attribute("name").value()).find("/plcopenxml/pou") != std::string_view::npos)
          for (const auto& e : children(data, "pou")) read_pou(e);
  }

  std::optional<Project> run() {
    for (std::size_t k = 0; k < text.size(); ++k)
      if (text[k] == '\n') line_starts.push_back(k + 1);
    pugi::xml_document doc;
    const auto r = doc.load_buffer(text.data(), text.size());
    if (!r) {
      SourceLoc l = at_offset(r.offset);
      l.column += 1;
      d.error(l, fmt::format("not well-formed XML: {}", r.description()));
      return std::nullopt;
    }
    const auto project = doc.document_element();
    if (local(project) != "project") {
      d.error(at(project), fmt::format("not a PLCopen file: the document element is <{}>, not <project>", project.name()));
      return std::nullopt;
    }
    const std::string ns = project.attribute("xmlns").value();
    p.schema = ns.find("tc6_0201") != std::string::npos ? "2.01" : "2.00";
    p.loc = at(project);
    p.name = child(project, "contentHeader").attribute("name").value();
    const auto file_header = child(project, "fileHeader");
    p.product = file_header.attribute("productName").value();
    p.product_version = file_header.attribute("productVersion").value();
    p.saved = child(project, "contentHeader").attribute("modificationDateTime").value();
    if (p.saved.empty()) p.saved = file_header.attribute("creationDateTime").value();
    // The project's description: contentHeader's Comment (the schema's place), else a documentation.
    const auto header = child(project, "contentHeader");
    p.chart_doc = child(header, "Comment") ? one_line(child(header, "Comment").text().get()) : documentation(header);
    add_data(project, nullptr);
    const auto types = child(project, "types");
    // Beremiz adds the data types of its svghmi library (svghmi/pous.xml, commit 9eb53af3) to a project
    // that uses the HMI; its plc.xml names them without declaring them. The file's own win.
    for (const auto& [name, base] : {std::pair{"HMI_SINT", "SINT"}, {"HMI_INT", "INT"}, {"HMI_DINT", "DINT"},
                                     {"HMI_LINT", "LINT"}, {"HMI_USINT", "USINT"}, {"HMI_UINT", "UINT"},
                                     {"HMI_UDINT", "UDINT"}, {"HMI_ULINT", "ULINT"}, {"HMI_REAL", "REAL"},
                                     {"HMI_BOOL", "BOOL"}, {"HMI_NODE", "BOOL"}})
      p.data_types[name] = {name, base, true, {}, "Beremiz's svghmi library (svghmi/pous.xml)", {}, {}, {}, {}};
    p.data_types["HMI_STRING"] = {"HMI_STRING", "string", false, {}, "Beremiz's svghmi library (svghmi/pous.xml)", {}, {}, {}, {}};
    for (const auto& list : children(types, "dataTypes"))
      for (const auto& dt : children(list, "dataType")) {
        Project::DataTypeDecl decl{dt.attribute("name").value(), {}, false, at(dt), {}, {}, {}, {}, {}};
        decl.initial = initial_value(dt);
        const auto base = child(dt, "baseType").first_child();
        const std::string_view kind = local(base);
        if (kind == "derived") decl.base = base.attribute("name").value();
        else if (kind == "subrangeSigned" || kind == "subrangeUnsigned") {
          decl.base = local(child(base, "baseType").first_child());
          decl.elementary = true;
          read_range(base, decl.lower, decl.upper);
        } else if (kind == "enum") {
          decl.base = "enum";
          decl.values = enum_values(base);
        } else if (kind == "array" || kind == "struct" || kind == "pointer" || kind == "string" ||
                   kind == "wstring") {
          decl.base = std::string(kind);
        } else {
          decl.base = std::string(kind);
          decl.elementary = true;
        }
        p.data_types[iec::upper(decl.name)] = std::move(decl);
      }
    for (const auto& pous : children(types, "pous"))
      for (const auto& e : children(pous, "pou")) read_pou(e);
    for (const auto& cs : children(child(project, "instances"), "configurations"))
      for (const auto& c : children(cs, "configuration")) {
        for (const auto& gv : children(c, "globalVars")) {
          const std::size_t first = p.globals.size();
          read_vars(gv, VarKind::Global, p.globals);
          for (std::size_t k = first; k < p.globals.size(); ++k) p.global_list[p.globals[k].name] = gv.attribute("name").value();
        }
        for (const auto& res : children(c, "resource")) read_resource(res);
      }
    same_spelling();
    return std::move(p);
  }

  // IEC names ignore case: every variable an element names and every instance a block calls is
  // written as it is declared (KP for kp), so the importer compares names as they are.
  void same_spelling() {
    std::map<std::string, std::string> global_names;
    for (const auto& g : p.globals) global_names.emplace(iec::upper(g.name), g.name);
    for (auto& pou : p.pous) {
      std::map<std::string, std::string> names = global_names;
      for (const auto& v : pou.vars) names[iec::upper(v.name)] = v.name;  // its own hide the globals
      auto declared = [&](std::string& written) {
        const std::size_t end = std::min(written.find_first_of(".["), written.size());
        const auto it = names.find(iec::upper(written.substr(0, end)));
        if (it != names.end()) written.replace(0, end, it->second);
      };
      for (auto& e : pou.elems) {
        if (!e.expression.empty()) declared(e.expression);
        if (!e.instance.empty()) declared(e.instance);
      }
    }
  }

};

}  // namespace

std::optional<Project> read_project(std::string_view xml, const std::string& path, Diagnostics& d) {
  return Reader{xml, path, d, {0}, {}}.run();
}

}  // namespace fbc::port::plc
