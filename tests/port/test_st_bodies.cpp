// The ST bodies the PLCopen export gives the DCC types (runtime/port/st, issue 34), checked without an
// IEC compiler: every name a body uses is a connector of its block type, one of its own locals,
// TA_MS, or IEC's; no local is a connector's name in another case (IEC names ignore case); every
// output is assigned. docs/porting.md records the runs with Beremiz's generator and matiec.
#include <catch2/catch.hpp>

#include <cctype>
#include <regex>
#include <set>
#include <string>

#include "engine/registry.hpp"
#include "runtime/port/plcopen.hpp"
#include "runtime/port/plcopen_iec.hpp"

using fbc::port::iec::upper;

namespace {

// The body without its (* comments *).
std::string st_code(std::string_view text) {
  std::string out;
  for (std::size_t k = 0; k < text.size(); ++k) {
    if (text.compare(k, 2, "(*") == 0) {
      const std::size_t end = text.find("*)", k + 2);
      k = end == std::string_view::npos ? text.size() : end + 1;
      continue;
    }
    out += text[k];
  }
  return out;
}

bool iec_word(const std::string& u) {
  static const std::set<std::string> kWords = {
      "IF", "THEN", "ELSIF", "ELSE", "END_IF", "AND", "OR", "XOR", "NOT", "TRUE", "FALSE", "VAR", "END_VAR", "MOD",
      "ABS", "MAX", "MIN", "SIN", "COS", "TAN", "ATAN", "EXP", "LN", "SQRT", "TRUNC", "REAL", "LREAL", "BOOL", "INT", "DINT", "LINT", "SINT", "USINT",
      "UINT", "UDINT", "DCC_FINITE", "TA_MS"};
  return kWords.count(u) > 0 || u.find("_TO_") != std::string::npos;
}

}  // namespace

TEST_CASE("ST bodies: each names only its block's connectors, its locals and IEC's, and assigns every output",
          "[port][plcopen][issue34]") {
  const auto types = fbc::port::st_body_types();
  REQUIRE(types.size() > 40);
  for (const std::string_view type : types) {
    if (type == "FINITE") continue;
    INFO(type);
    const fbc::BlockType* bt = fbc::BlockRegistry::global().find(type);
    REQUIRE(bt);
    const std::string code = st_code(fbc::port::st_body_source(type));
    std::set<std::string> pins, outputs, locals;  // upper case
    for (const auto& p : bt->pins) {
      const std::string n = upper(fbc::port::iec::safe_name(p.name));  // as the export names them
      pins.insert(n);
      if (p.dir == fbc::PinDir::Out) outputs.insert(n);
    }
    if (const auto var = code.find("VAR\n"); var != std::string::npos) {
      const std::string decls = code.substr(var + 4, code.find("END_VAR") - var - 4);
      const std::regex decl(R"(([A-Za-z_][A-Za-z0-9_]*)\s*:(?!=))");
      for (std::sregex_iterator it(decls.begin(), decls.end(), decl), end; it != end; ++it) {
        const std::string u = upper((*it)[1].str());
        CHECK_FALSE(pins.count(u));  // `ti` beside input TI is one name to IEC
        CHECK(u.back() != '_');
        locals.insert(u);
      }
    }
    const std::string body = code.substr(code.find("END_VAR") == std::string::npos ? 0 : code.find("END_VAR") + 7);
    std::set<std::string> used, assigned;
    const std::regex name(R"([A-Za-z_][A-Za-z0-9_]*)"), assignment(R"(([A-Za-z_][A-Za-z0-9_]*)\s*:=)");
    for (std::sregex_iterator it(body.begin(), body.end(), name), end; it != end; ++it) {
      // A number's exponent (3.4028235E38) is no name.
      if (it->position() > 0 && std::isdigit(static_cast<unsigned char>(body[static_cast<std::size_t>(it->position()) - 1])))
        continue;
      const std::string u = upper(it->str());
      if (iec_word(u)) continue;
      INFO("name " << it->str());
      CHECK((pins.count(u) || locals.count(u)));
      used.insert(u);
    }
    for (std::sregex_iterator it(body.begin(), body.end(), assignment), end; it != end; ++it)
      assigned.insert(upper((*it)[1].str()));
    for (const auto& o : outputs) {
      INFO("output " << o);
      CHECK(assigned.count(o));
    }
    for (const auto& l : locals) {
      INFO("local " << l);
      CHECK(used.count(l));
    }
  }
}
