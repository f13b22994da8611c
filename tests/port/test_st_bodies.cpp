// The ST bodies the PLCopen export gives the DCC types (runtime/port/st, issue 34), checked without an
// IEC compiler: every name a body uses is a connector of its block type, one of its own locals,
// TA_MS, or IEC's; no local is a connector's name in another case (IEC names ignore case); every
// output is assigned. docs/porting.md records the runs with Beremiz's generator and matiec.
#include <catch2/catch.hpp>

#include <cctype>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "engine/registry.hpp"
#include "tests/support/chart_fixture.hpp"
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
      "UINT", "UDINT", "DCC_FINITE", "TA_MS", "FOR", "TO", "DO", "END_FOR", "EXIT", "ARRAY", "OF"};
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

TEST_CASE("ST bodies: every DCC type has one, and none computes a REAL with a literal operand", "[port][plcopen][issue34]") {
  // A type without a body is exported without one, and no IEC tool can run the export.
  const auto types = fbc::port::st_body_types();
  const std::set<std::string_view> have(types.begin(), types.end());
  for (const fbc::BlockType* bt : fbc::BlockRegistry::global().all()) {
    if (!bt->dcc_standard) continue;
    INFO(bt->name);
    CHECK(have.count(bt->name));
  }
  // matiec writes a REAL literal as a C double (X * 0.5 becomes a double product), so an
  // expression with one computes in double and rounds once, not in REAL step by step as fbchart's
  // block does (PLI20 differed in the last bit in 809 of 3000 cycles that way). Allowed: LREAL
  // expressions, comparisons, and the exact X + 0.0.
  // A binary operator with a REAL literal on either side (a unary minus is a literal's sign).
  const std::regex real_operand(
      R"([A-Za-z0-9_)]\s*[-+*/]\s*\(?\s*[0-9]+\.[0-9]|[0-9]\.[0-9]+(E-?[0-9]+)?\s*\)?\s*[-+*/]\s*[A-Za-z0-9_(])");
  for (const std::string_view type : types) {
    INFO(type);
    std::istringstream lines(st_code(fbc::port::st_body_source(type)));
    for (std::string line; std::getline(lines, line);) {
      if (line.find("LREAL") != std::string::npos || line.find("+ 0.0)") != std::string::npos) continue;
      INFO(line);
      CHECK_FALSE(std::regex_search(line, real_operand));
    }
  }
}

TEST_CASE("ST bodies: a body's array local is exported as TC6 writes an array", "[port][plcopen][issue34]") {
  // DEL keeps the last 129 inputs in ARRAY [0..128] OF REAL; TC6 has no <ARRAY [0..128] OF REAL/>
  // element (Beremiz's generator stops on it), but <array> with its dimension and base type.
  fbc::testing::TempDir dir;
  const std::string chart = dir.write("dead.xml", R"(<chart name="dead" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface><input name="x"/><output name="y" from="d.Y"/></interface>
  <blocks><block type="DEL" name="d"><pin name="X" input="x"/><pin name="N" value="3"/></block></blocks>
</chart>
)");
  const auto r = fbc::testing::run_fbchart("export --to plcopen " + fbc::testing::quoted(chart) + " -o " +
                                           fbc::testing::quoted(dir.file("dead.plc.xml")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string xml = fbc::testing::file_contents(dir.file("dead.plc.xml"));
  CHECK_THAT(xml, Catch::Contains("<variable name=\"ring\"><type><array><dimension lower=\"0\" upper=\"128\"/>"
                                  "<baseType><REAL/></baseType></array></type></variable>"));
  CHECK_THAT(xml, !Catch::Contains("<ARRAY"));
}
