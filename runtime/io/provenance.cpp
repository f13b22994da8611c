#include "runtime/io/provenance.hpp"

#include <fmt/format.h>

#include "engine/text.hpp"
#include "runtime/io/format.hpp"
#include "runtime/io/plot.hpp"
#include "runtime/io/sha256.hpp"
#include "runtime/io/version.hpp"

namespace fbc {

std::vector<std::string> provenance(const CompiledChart& c, const std::vector<std::string>& set_args) {
  std::vector<std::string> lines;
  lines.push_back(fmt::format("fbchart {}", version()));
  for (std::size_t k = 0; k < c.files.size(); ++k) {
    lines.push_back(fmt::format("{}: {} sha256:{}", k == 0 ? "chart" : "file", c.files[k],
                                sha256_hex(read_file(c.files[k]).value_or(""))));
  }
  if (!set_args.empty()) {
    std::string s = "set:";
    for (const auto& a : set_args) s += " " + a;
    lines.push_back(s);
  }
  std::string p = "parameters:";
  // A parameter whose value reaches nothing (a sub-chart's sampling="Ts", which runs at the including
  // chart's times) is marked so: its value is not what the run ran at.
  for (const auto& prm : c.params)
    p += fmt::format(" {}={}{}{}", prm.name, format_value(prm.value, prm.type),
                     prm.unit.empty() ? "" : "[" + prm.unit + "]", prm.unread.empty() ? "" : "(unread)");
  lines.push_back(p);
  return lines;
}

std::string comment_safe(std::string_view line) {
  std::string s;
  s.reserve(line.size());
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char ch = line[k];
    const auto u = static_cast<unsigned char>(ch);
    // U+0085, U+2028 and U+2029 end a line in C# (and in JavaScript): escaped as the others.
    if (line.substr(k).starts_with("\xC2\x85") || line.substr(k).starts_with("\xE2\x80\xA8") ||
        line.substr(k).starts_with("\xE2\x80\xA9")) {
      s += u == 0xC2 ? "\\u0085" : line[k + 2] == '\xA8' ? "\\u2028" : "\\u2029";
      k += u == 0xC2 ? 1 : 2;
      continue;
    }
    if (u >= 0x20 && u != 0x7F) s += ch;
    else if (ch == '\n') s += "\\n";
    else if (ch == '\r') s += "\\r";
    else if (ch == '\t') s += "\\t";
    else s += fmt::format("\\x{:02X}", u);
  }
  return s;
}

std::string comment_head(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += "# " + comment_safe(l) + "\n";
  return s;
}

std::string comment_text(const std::vector<std::string>& lines) {
  std::string s;
  for (std::size_t k = 0; k < lines.size(); ++k) s += (k ? "\n" : "") + comment_safe(lines[k]);
  return s;
}

std::string with_metadata(std::string svg, const std::string& head) {
  svg.insert(svg.find('\n') + 1, "<metadata>\n" + plot::xml_text(head) + "</metadata>\n");
  return svg;
}

}  // namespace fbc
