// Reads the PLCopen shape plcopen_export writes back into a chart file: one
// runtime group per task, its POU's blocks in executionOrderId order, the
// resource's global variables as the interface and the parameters.
#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <pugixml.hpp>

#include "engine/units.hpp"
#include "runtime/port/document.hpp"
#include "runtime/port/plcopen.hpp"

namespace fbc::port {

namespace {

struct Importer {
  std::string_view text;
  std::string path;
  Diagnostics& diags;
  std::vector<std::size_t> line_starts;

  SourceLoc at(const pugi::xml_node& n) const {
    const std::ptrdiff_t off = n.offset_debug();
    SourceLoc l{intern_file_name(path), 0, 0};
    if (off < 0) return l;
    const auto it = std::upper_bound(line_starts.begin(), line_starts.end(), static_cast<std::size_t>(off));
    l.line = static_cast<int>(it - line_starts.begin());
    l.column = static_cast<int>(static_cast<std::size_t>(off) - line_starts[static_cast<std::size_t>(l.line - 1)]);
    return l;
  }

  std::string type_of(const pugi::xml_node& var) {
    const auto t = var.child("type").first_child();
    const std::string name = t.name();
    if (!parse_type(name)) {
      diags.error(at(var), fmt::format("variable '{}': type '{}' is not one fbchart has (BOOL, INT, DINT, REAL, LREAL)",
                                       var.attribute("name").value(), name.empty() ? "(none)" : name));
      return "REAL";
    }
    return name;
  }
  static std::string unit_of(const pugi::xml_node& var) {
    for (const auto& d : var.child("addData").children("data"))
      if (std::string_view(d.attribute("name").value()) == "urn:fbchart:unit")
        return d.first_child().attribute("value").value();
    return {};
  }
  // IEC literals back into chart literals: TRUE/FALSE, typed forms REAL#1.0.
  static std::string literal(std::string s) {
    if (const auto h = s.find('#'); h != std::string::npos) s = s.substr(h + 1);
    if (s == "TRUE") return "true";
    if (s == "FALSE") return "false";
    return s;
  }
  static std::string attr(const std::string& name, const std::string& value) {
    return value.empty() ? std::string() : fmt::format(" {}=\"{}\"", name, html_escape(value));
  }

  std::string run() {
    line_starts.push_back(0);
    for (std::size_t k = 0; k < text.size(); ++k)
      if (text[k] == '\n') line_starts.push_back(k + 1);
    pugi::xml_document doc;
    const auto r = doc.load_buffer(text.data(), text.size());
    if (!r) {
      SourceLoc l{intern_file_name(path), 0, 0};
      const auto it = std::upper_bound(line_starts.begin(), line_starts.end(), static_cast<std::size_t>(r.offset));
      l.line = static_cast<int>(it - line_starts.begin());
      l.column = static_cast<int>(static_cast<std::size_t>(r.offset) - line_starts[static_cast<std::size_t>(l.line - 1)]) + 1;
      diags.error(l, fmt::format("not well-formed XML: {}", r.description()));
      return {};
    }
    const auto project = doc.child("project");
    if (!project) {
      diags.error({intern_file_name(path), 1, 1}, "not a PLCopen file: no <project> element");
      return {};
    }
    const std::string name = project.child("contentHeader").attribute("name").value();
    const auto resource = project.child("instances").child("configurations").child("configuration").child("resource");
    if (!resource) {
      diags.error(at(project), "no <configuration>/<resource>: the tasks (runtime groups) are missing");
      return {};
    }
    std::int64_t base = 0;
    for (const auto& d : resource.child("addData").children("data"))
      if (std::string_view(d.attribute("name").value()) == "urn:fbchart:baseClock")
        base = d.first_child().attribute("ns").as_llong();

    std::map<std::string, pugi::xml_node> globals_by_list;
    for (const auto& gv : resource.children("globalVars")) globals_by_list[gv.attribute("name").value()] = gv;
    std::map<std::string, std::string> kind;  // global name -> inputs/outputs/signals/parameters
    for (const auto& [list, gv] : globals_by_list)
      for (const auto& v : gv.children("variable")) kind[v.attribute("name").value()] = list;

    std::map<std::string, pugi::xml_node> pous;
    for (const auto& p : project.child("types").child("pous").children("pou")) pous[p.attribute("name").value()] = p;

    struct Group {
      int number;
      std::string sampling;
      pugi::xml_node pou;
    };
    std::vector<Group> groups;
    int n = 0;
    std::int64_t gcd = 0;
    for (const auto& t : resource.children("task")) {
      ++n;
      const std::string tname = t.attribute("name").value();
      int number = n;
      if (tname.rfind("group", 0) == 0) number = std::atoi(tname.c_str() + 5);
      std::string interval = t.attribute("interval").value();
      if (interval.rfind("T#", 0) == 0 || interval.rfind("t#", 0) == 0) interval = interval.substr(2);
      std::string why;
      const auto ns = parse_duration_ns(interval, &why);
      if (!ns || *ns <= 0) {
        diags.error(at(t), fmt::format("task '{}': interval '{}' is not a sampling time: {}", tname,
                                       t.attribute("interval").value(), why));
        continue;
      }
      gcd = std::gcd(gcd, *ns);
      const auto inst = t.child("pouInstance");
      const auto pou = pous.find(inst.attribute("typeName").value());
      if (pou == pous.end()) {
        diags.error(at(t), fmt::format("task '{}': no POU '{}' for its program instance", tname,
                                       inst.attribute("typeName").value()));
        continue;
      }
      groups.push_back({number, interval, pou->second});
    }
    if (base == 0) base = gcd;  // no fbchart base clock recorded: the tasks' common divisor
    if (diags.has_errors()) return {};

    // Block outputs written to a global by an outVariable: where "from=" of a reader in another group points.
    std::map<std::string, std::string> writer_of;
    for (const auto& g : groups) {
      std::map<std::string, std::string> instance;  // localId -> instanceName
      for (const auto& b : g.pou.child("body").child("FBD").children("block"))
        instance[b.attribute("localId").value()] = b.attribute("instanceName").value();
      for (const auto& o : g.pou.child("body").child("FBD").children("outVariable")) {
        const auto c = o.child("connectionPointIn").child("connection");
        writer_of[o.child_value("expression")] =
            instance[c.attribute("refLocalId").value()] + "." + c.attribute("formalParameter").value();
      }
    }

    std::string out = fmt::format("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- Imported by fbchart import "
                                  "plcopen from {} -->\n<chart name=\"{}\" baseClock=\"{}\">\n  <runtimeGroups>\n",
                                  html_escape(path), html_escape(name), format_duration(base));
    for (const auto& g : groups)
      out += fmt::format("    <group number=\"{}\" sampling=\"{}\"/>\n", g.number, html_escape(g.sampling));
    out += "  </runtimeGroups>\n  <parameters>\n";
    for (const auto& v : globals_by_list["parameters"].children("variable"))
      out += fmt::format("    <param name=\"{}\" type=\"{}\" value=\"{}\"{}/>\n", v.attribute("name").value(),
                         type_of(v), literal(v.child("initialValue").child("simpleValue").attribute("value").value()),
                         attr("unit", unit_of(v)));
    out += "  </parameters>\n  <interface>\n";
    for (const auto& v : globals_by_list["inputs"].children("variable"))
      out += fmt::format("    <input name=\"{}\" type=\"{}\"{} default=\"{}\"/>\n", v.attribute("name").value(),
                         type_of(v), attr("unit", unit_of(v)),
                         literal(v.child("initialValue").child("simpleValue").attribute("value").value()));
    for (const auto& v : globals_by_list["outputs"].children("variable")) {
      const std::string oname = v.attribute("name").value();
      const auto w = writer_of.find(oname);
      if (w == writer_of.end()) {
        diags.error(at(v), fmt::format("output '{}': no outVariable of any POU writes it", oname));
        continue;
      }
      out += fmt::format("    <output name=\"{}\" type=\"{}\"{} from=\"{}\"/>\n", oname, type_of(v),
                         attr("unit", unit_of(v)), w->second);
    }
    out += "  </interface>\n  <blocks>\n";
    for (const auto& g : groups) {
      const auto fbd = g.pou.child("body").child("FBD");
      if (!fbd) {
        diags.error(at(g.pou), fmt::format("POU '{}' has no FBD body", g.pou.attribute("name").value()));
        continue;
      }
      std::map<std::string, pugi::xml_node> by_id;
      for (const auto& e : fbd.children()) by_id[e.attribute("localId").value()] = e;
      std::vector<pugi::xml_node> blocks;
      for (const auto& b : fbd.children("block")) blocks.push_back(b);
      std::stable_sort(blocks.begin(), blocks.end(), [](auto& a, auto& b) {
        return a.attribute("executionOrderId").as_ullong() < b.attribute("executionOrderId").as_ullong();
      });
      for (const auto& b : blocks) {
        out += fmt::format("    <block type=\"{}\" name=\"{}\" group=\"{}\">", b.attribute("typeName").value(),
                           b.attribute("instanceName").value(), g.number);
        for (const auto& v : b.child("inputVariables").children("variable")) {
          const auto c = v.child("connectionPointIn").child("connection");
          if (!c) continue;  // the block's default
          const std::string pin = v.attribute("formalParameter").value();
          const auto src = by_id.find(c.attribute("refLocalId").value());
          if (src == by_id.end()) {
            diags.error(at(c), fmt::format("{}.{}: refLocalId {} names no element of the POU",
                                           b.attribute("instanceName").value(), pin, c.attribute("refLocalId").value()));
            continue;
          }
          const std::string sname = src->second.name();
          if (sname == "block") {
            // Reading a block that runs later (or itself) is the previous cycle's value: said so, as the
            // exported chart had it.
            const bool later = src->second.attribute("executionOrderId").as_ullong() >=
                               b.attribute("executionOrderId").as_ullong();
            out += fmt::format("<pin name=\"{}\" from=\"{}.{}\"{}/>", pin, src->second.attribute("instanceName").value(),
                               c.attribute("formalParameter").value(), later ? " feedback=\"true\"" : "");
            continue;
          }
          const std::string expr = src->second.child_value("expression");
          const auto k = kind.find(expr);
          if (k == kind.end())
            out += fmt::format("<pin name=\"{}\" value=\"{}\"/>", pin, html_escape(literal(expr)));
          else if (k->second == "parameters")
            out += fmt::format("<pin name=\"{}\" param=\"{}\"/>", pin, expr);
          else if (k->second == "inputs")
            out += fmt::format("<pin name=\"{}\" input=\"{}\"/>", pin, expr);
          else if (writer_of.count(expr))
            out += fmt::format("<pin name=\"{}\" from=\"{}\"/>", pin, writer_of[expr]);
          else
            diags.error(at(src->second), fmt::format("{}.{}: global '{}' is written by no POU",
                                                     b.attribute("instanceName").value(), pin, expr));
        }
        out += "</block>\n";
      }
    }
    out += "  </blocks>\n</chart>\n";
    return diags.has_errors() ? std::string() : out;
  }
};

}  // namespace

std::string plcopen_import(std::string_view xml, const std::string& path, Diagnostics& diags) {
  return Importer{xml, path, diags, {}}.run();
}

}  // namespace fbc::port
