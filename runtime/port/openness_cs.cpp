#include "runtime/port/openness_cs.hpp"

#include <fmt/format.h>

namespace fbc::port::cs {

std::string string_literal(const std::string& s) {
  std::string o = "\"";
  for (std::size_t k = 0; k < s.size(); ++k) {
    const char c = s[k];
    const auto u = static_cast<unsigned char>(c);
    // Every character C# takes for a line's end (control characters, U+0085, U+2028, U+2029) as
    // an escape: a regular string literal may hold none of them.
    const std::string_view rest = std::string_view(s).substr(k);
    if (rest.starts_with("\xC2\x85") || rest.starts_with("\xE2\x80\xA8") || rest.starts_with("\xE2\x80\xA9")) {
      o += u == 0xC2 ? "\\u0085" : s[k + 2] == '\xA8' ? "\\u2028" : "\\u2029";
      k += u == 0xC2 ? 1 : 2;
      continue;
    }
    if (c == '"' || c == '\\') o += '\\';
    if (u < 0x20 || u == 0x7F) {
      o += c == '\n' ? std::string("\\n") : c == '\r' ? std::string("\\r") : c == '\t' ? std::string("\\t")
                                                                           : fmt::format("\\u{:04X}", u);
      continue;
    }
    o += c;
  }
  return o + "\"";
}

std::string usings(bool reader) {
  std::string o = "using System;\n";
  o += "using System.Collections.Generic;\n";
  o += "using System.Globalization;\n";
  if (reader) o += "using System.IO;\nusing System.Text;\n";
  o += "using Siemens.Engineering;\n"
       "using Siemens.Engineering.MC.Drives;\n"
       "using Siemens.Engineering.MC.Drives.Dcc;\n"
       "using Siemens.Engineering.MC.Drives.Dcc.DccExceptions;\n\n";
  return o;
}

std::string report_helpers(const std::string& tool) {
  return fmt::format(R"CS(    static int failures;

    static void Fail(string what, Exception e)
    {{
        ++failures;
        Console.Error.WriteLine("{0}: " + what + ": " + e.GetType().Name + ": " + e.Message);
    }}

    static void Fail(string what, string why)
    {{
        ++failures;
        Console.Error.WriteLine("{0}: " + what + ": " + why);
    }}
)CS",
                     tool);
}

const char* const kApiSurface = "types and members of the DCC Openness API as verified against the V20/V21 assemblies";

}  // namespace fbc::port::cs
