// fbchart import plcopen on FBD programs written the way Beremiz, OpenPLC Editor and CODESYS
// write them (tests/port/plcopen, described in its README.md): each imported, checked and run,
// its outputs compared cycle by cycle with IEC 61131-3 semantics worked out independently.
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "engine/compiler.hpp"
#include "engine/context.hpp"
#include "runtime/port/plcopen.hpp"
#include "runtime/port/plcopen_iec.hpp"
#include "tests/support/chart_fixture.hpp"
#include "tests/support/float_bits.hpp"
#include <filesystem>

using namespace fbc;
using namespace fbc::testing;

namespace {

std::string sample(const std::string& name) { return source_dir() + "/tests/port/plcopen/" + name; }

// Imports a sample into dir and compiles it; the diagnostics of the import in *diags.
std::shared_ptr<const CompiledChart> import_sample(const std::string& name, const TempDir& dir, Diagnostics& d,
                                                   port::PlcopenImportOptions opt = {}) {
  const auto r = port::plcopen_import(file_contents(sample(name)), sample(name), opt, d);
  if (r.files.empty()) return nullptr;
  for (const auto& [file, text] : r.files) dir.write(file, text);
  Diagnostics c;
  auto chart = compile_file(dir.file(r.files[0].first), {}, c);
  INFO(diag_text(c));
  CHECK(c.warning_count() == 0);
  return chart;
}

// Imports a sample that must import cleanly.
std::shared_ptr<const CompiledChart> must_import(const std::string& name, const TempDir& dir) {
  Diagnostics d;
  auto c = import_sample(name, dir, d);
  INFO(diag_text(d));
  REQUIRE(c);
  CHECK(d.error_count() == 0);
  return c;
}

struct ImportRun {
  Context ctx;
  explicit ImportRun(std::shared_ptr<const CompiledChart> c) : ctx(std::move(c)) {}
  Slot slot(const std::string& n) {
    const auto s = ctx.chart().find_signal(n);
    INFO(n);
    REQUIRE(s);
    return s->slot;
  }
  void set(const std::string& n, double v) { ctx.write(slot(n), v); }
  double get(const std::string& n) { return ctx.read(slot(n)); }
  // One cycle of the (single) task: every base-clock tick of its period.
  void cycle() {
    const auto ticks = ctx.chart().groups[0].period_ticks;
    for (std::int64_t k = 0; k < ticks; ++k) ctx.step();
  }
};


}  // namespace

TEST_CASE("plcopen import: Beremiz PI loop, all executionOrderId 0, a feedback through a variable", "[port][plcopen]") {
  TempDir dir;
  const auto c = must_import("beremiz_pi.xml", dir);
  CHECK(c->name == "PI_test");  // "PI test" is no identifier
  REQUIRE(c->groups.size() == 1);
  CHECK(c->groups[0].period_ticks * c->base_clock_ns == 10'000'000);
  // Stimulus A (README): sp = 2, pv = 1. Replica in float: acc += err·ki_dt; u = LIMIT(err·kp + acc).
  ImportRun r(c);
  r.set("sp", 2.0);
  r.set("pv", 1.0);
  float acc = 0;
  const float kp = 0.5f, ki = 0.01f;
  const std::uint32_t readme[] = {0x3f028f5c, 0x3f051eb8, 0x3f07ae14, 0, 0x3f0ccccd, 0, 0, 0, 0, 0x3f199999};
  for (int k = 1; k <= 10; ++k) {
    r.cycle();
    const float err = 2.0f - 1.0f;
    acc = acc + err * ki;
    const float u = std::min(10.0f, std::max(-10.0f, err * kp + acc));
    INFO("cycle " << k);
    CHECK(real_bits(r.get("u")) == real_bits(u));
    if (readme[k - 1]) CHECK(real_bits(r.get("u")) == readme[k - 1]);
  }
  // Stimulus B: sp = 100, pv = 0: u at LIMIT's upper bound.
  ImportRun rb(c);
  rb.set("sp", 100.0);
  for (int k = 1; k <= 3; ++k) {
    rb.cycle();
    CHECK(rb.get("u") == 10.0);
  }
}

TEST_CASE("plcopen import: OpenPLC logic, negated pin, RS, R_TRIG, TON, based literals, located I/O", "[port][plcopen]") {
  TempDir dir;
  const auto c = must_import("openplc_logic.xml", dir);
  ImportRun r(c);
  struct Row {
    bool a, b, c;
    int n;
    bool out_and, out_or, latch, pulse, delayed, n_gt, n_eq;
    double sel_out;
  };
  // README table: %IX inputs, %QX outputs.
  const Row rows[] = {{true, false, true, 10, true, true, true, true, false, false, false, -2.25},
                      {true, false, false, 255, true, false, true, false, false, true, true, -2.25},
                      {false, true, false, 11, false, true, false, false, false, true, false, 1.5}};
  int k = 0;
  for (const auto& row : rows) {
    ++k;
    r.set("a", row.a);
    r.set("b", row.b);
    r.set("c", row.c);
    r.set("n", row.n);
    r.cycle();
    INFO("cycle " << k);
    CHECK(r.get("out_and") == row.out_and);
    CHECK(r.get("out_or") == row.out_or);
    CHECK(r.get("latch") == row.latch);
    CHECK(r.get("pulse") == row.pulse);
    CHECK(r.get("delayed") == row.delayed);
    CHECK(r.get("n_gt") == row.n_gt);
    CHECK(r.get("n_eq") == row.n_eq);
    CHECK(r.get("sel_out") == row.sel_out);
  }
  // TON with PT = T#50ms in a 5 ms task: IN from cycle 1 on gives Q from cycle 11 (⌈50/5⌉ cycles later).
  ImportRun t(c);
  t.set("a", 1);
  for (int cyc = 1; cyc <= 12; ++cyc) {
    t.cycle();
    INFO("cycle " << cyc);
    CHECK(t.get("delayed") == (cyc >= 11 ? 1.0 : 0.0));
  }
}

TEST_CASE("plcopen import: a user function block becomes a sub-chart, connector and continuations", "[port][plcopen]") {
  TempDir dir;
  const auto c = must_import("user_fb.xml", dir);
  CHECK(std::filesystem::exists(dir.file("Lag.xml")));
  // y := state + k·(x − state); two instances with their own state; lag2 reads lag1 of the same cycle.
  ImportRun r(c);
  r.set("u_in", 8.0);
  double s1 = 0, s2 = 0;
  const double readme_y2[] = {1.0, 2.25, 3.4375, 4.453125};  // exact in binary
  for (int k = 1; k <= 6; ++k) {
    r.cycle();
    s1 = s1 + 0.5 * (8.0 - s1);
    s2 = s2 + 0.25 * (s1 - s2);
    INFO("cycle " << k);
    CHECK(r.get("y1") == s1);
    CHECK(r.get("y2") == s2);
    if (k <= 4) CHECK(r.get("y2") == readme_y2[k - 1]);
  }
}

TEST_CASE("plcopen import: CODESYS FBD and CFC, network order, a variable assigned after it is read", "[port][plcopen]") {
  for (const std::string file : {"codesys_scale.xml", "codesys_scale_cfc.xml", "codesys_device.xml"}) {
    INFO(file);
    TempDir dir;
    Diagnostics d;
    // REAL_TO_INT rounds where R_I truncates: refused, naming it at its line.
    CHECK(!import_sample(file, dir, d));
    CHECK_THAT(diag_text(d), Catch::Contains("REAL_TO_INT rounds to the nearest integer"));
    CHECK_THAT(diag_text(d), Catch::Contains(file + ":"));
    // With --partial the rest imports, and root_i is said to be left out.
    Diagnostics p;
    port::PlcopenImportOptions opt;
    opt.partial = true;
    const auto c = import_sample(file, dir, p, opt);
    INFO(diag_text(p));
    REQUIRE(c);
    CHECK_THAT(diag_text(p), Catch::Contains("output 'root_i' left out"));
    if (file == "codesys_device.xml")  // the POU from the resource's addData, run by its task
      CHECK(c->groups[0].period_ticks * c->base_clock_ns == 20'000'000);
    else
      CHECK_THAT(diag_text(p), Catch::Contains("no task gives program 'PLC_PRG' a cycle time"));
    ImportRun r(c);
    const int raw[] = {57, -20, 900};
    float prev = 0;
    for (int k = 0; k < 3; ++k) {
      r.set("raw", raw[k]);
      r.cycle();
      const float level = std::min(100.0f, std::max(static_cast<float>(raw[k]) * 0.5f / 4.0f, 0.0f));
      INFO("cycle " << k + 1);
      CHECK(r.get("level") == level);
      CHECK(r.get("delta") == level - prev);  // prev_level is assigned after delta: last cycle's level
      CHECK(real_bits(r.get("root")) == real_bits(std::sqrt(std::fabs(static_cast<float>(raw[k])))));
      prev = level;
    }
  }
}

TEST_CASE("plcopen import: what cannot be represented is an error at its place, nothing written", "[port][plcopen]") {
  TempDir dir;
  struct Case {
    std::string file, where, what;
  } cases[] = {
      {"st_body.xml", "st_body.xml:38:", "program 'program0' has an ST body"},
      {"ld_body.xml", "ld_body.xml:41:", "program 'program0' has an LD body"},
      {"unknown_fb.xml", "unknown_fb.xml:101:", "block type 'PID_FIXCYCLE' (instance pid0)"},
      {"unknown_fb.xml", "unknown_fb.xml:47:", "addData 'http://www.3s-software.com/plcopenxml/attributes'"},
      {"unknown_fb.xml", "unknown_fb.xml:231:", "addData 'http://www.example.com/plc/pragmas'"},
  };
  for (const auto& k : cases) {
    INFO(k.file);
    const std::string out = dir.file(k.file);
    const auto r = run_fbchart("import plcopen " + sample(k.file) + " -o " + out);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(k.where) && Catch::Contains(k.what));
    CHECK_THAT(r.err, Catch::Contains("nothing written"));
    CHECK(!std::filesystem::exists(out));
  }
}

TEST_CASE("plcopen import --partial: a block whose source was skipped is said to compute from its default",
          "[port][plcopen]") {
  TempDir dir;
  const auto r = run_fbchart("import plcopen " + sample("unknown_fb.xml") + " --partial -o " + dir.file("c.xml"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  // pid0 (PID_FIXCYCLE) is skipped; ADD_8 read its Y.
  CHECK_THAT(r.err, Catch::Contains("unknown_fb.xml:187:17: warning: ADD_8.IN1: what feeds it was skipped, so it "
                                    "keeps its default and the block computes with that"));
}

TEST_CASE("plcopen import: the CLI writes the chart set, checks it and refuses to overwrite", "[port][plcopen]") {
  TempDir dir;
  const std::string out = dir.file("lags.xml");
  auto r = run_fbchart("import plcopen " + sample("user_fb.xml") + " -o " + out);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("Lag.xml"));
  r = run_fbchart("check " + out);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("lag1.ADD_6") && Catch::Contains("lag2.SUB_3"));
  r = run_fbchart("import plcopen " + sample("user_fb.xml") + " -o " + out);
  CHECK(r.exit_code == 1);  // exists: --force to overwrite
  CHECK(run_fbchart("import plcopen " + sample("user_fb.xml") + " -o " + out + " --force").exit_code == 0);
  // Sub-chart files cannot go to standard output.
  r = run_fbchart("import plcopen " + sample("user_fb.xml"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("give -o chart.xml"));
  // The mapping table, as docs/porting.md has it.
  r = run_fbchart("import --mapping");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("| LIMIT | MN, IN, MX | LIM, LIM_I, LIM_D |"));
  CHECK_THAT(file_contents(source_dir() + "/docs/porting.md"), Catch::Contains(r.out));
}

TEST_CASE("plcopen import: IEC literals", "[port][plcopen]") {
  struct Case {
    const char* in;
    const char* text;
    bool time;
  } ok[] = {{"2#1010", "10", false},     {"16#FF", "255", false},       {"8#17", "15", false},
            {"INT#16#FFFF", "-1", false}, {"1_000", "1000", false},      {"REAL#1.5", "1.5", false},
            {"-2.25", "-2.25", false},    {"1.5E3", "1.5e3", false},     {"TRUE", "true", false},
            {"BOOL#0", "false", false},   {"T#50ms", "0.05", true},      {"TIME#1m30s", "90", true},
            {"t#1h2m", "3720", true},     {"T#250us", "0.00025", true},  {"T#1.5s", "1.5", true}};
  for (const auto& k : ok) {
    INFO(k.in);
    std::string why;
    const auto l = port::iec::parse_literal(k.in, &why);
    INFO(why);
    REQUIRE(l);
    CHECK(l->text == k.text);
    CHECK(l->time == k.time);
  }
  for (const char* bad : {"2#102", "16#", "SINT#5", "INT#1.5", "T#5", "T#5xs", "BOOL#2", "1.2.3"}) {
    INFO(bad);
    std::string why;
    CHECK(!port::iec::parse_literal(bad, &why));
    CHECK(!why.empty());
  }
}

TEST_CASE("plcopen import: each IEC function maps to blocks that compute it", "[port][plcopen]") {
  using port::iec::recipe;
  std::string why;
  // Five inputs: a chain, left to right.
  const auto add = recipe("ADD", DataType::INT, {"IN1", "IN2", "IN3", "IN4", "IN5"}, &why);
  REQUIRE(add);
  REQUIRE(add->blocks.size() == 2);
  CHECK(add->blocks[0].type == "ADD_I");
  CHECK(add->blocks[1].pins[0].second.kind == port::iec::Arg::Kind::Node);
  CHECK(add->blocks[1].pins[1].second.iec == "IN5");
  CHECK(recipe("GE", DataType::REAL, {"IN1", "IN2"}, &why)->blocks[1].type == "NOT");
  CHECK(recipe("SEL", DataType::BOOL, {"G", "IN0", "IN1"}, &why)->blocks[0].type == "BSW");
  CHECK(!recipe("AND", DataType::INT, {"IN1", "IN2"}, &why));
  CHECK_THAT(why, Catch::Contains("bitwise"));
  CHECK(!recipe("GT", DataType::REAL, {"IN1", "IN2", "IN3"}, &why));
  CHECK(recipe("CTU", std::nullopt, {"CU", "R", "PV"}, &why));
  CHECK(recipe("CTUD", std::nullopt, {"CU", "CD", "R", "LD", "PV"}, &why));
  CHECK(!recipe("SQRT", DataType::LREAL, {"IN"}, &why));
  CHECK(recipe("MOVE", DataType::REAL, {"IN"}, &why)->passthrough == "IN");
}

TEST_CASE("plcopen import: a program no task runs, an extension's external variable, an output never written",
          "[port][plcopen]") {
  // Beremiz shape: the program instance stands in the resource, not in a task; PyVar comes from a
  // Python extension (no global declares it).
  const std::string xml = R"(<?xml version="1.0" encoding="utf-8"?>
<project xmlns="http://www.plcopen.org/xml/tc6_0201">
  <fileHeader companyName="Unknown" productName="Unnamed" productVersion="1" creationDateTime="2024-01-01T00:00:00"/>
  <contentHeader name="ext"><coordinateInfo><fbd><scaling x="0" y="0"/></fbd><ld><scaling x="0" y="0"/></ld><sfc><scaling x="0" y="0"/></sfc></coordinateInfo></contentHeader>
  <types><dataTypes/><pous>
    <pou name="prog" pouType="program">
      <interface>
        <outputVars><variable name="idle"><type><INT/></type><initialValue><simpleValue value="7"/></initialValue></variable></outputVars>
        <localVars><variable name="twice"><type><DINT/></type></variable></localVars>
        <externalVars><variable name="PyVar"><type><DINT/></type></variable></externalVars>
      </interface>
      <body><FBD>
        <inVariable localId="1"><position x="0" y="0"/><connectionPointOut/><expression>PyVar</expression></inVariable>
        <block localId="2" typeName="ADD" executionOrderId="0"><position x="50" y="0"/>
          <inputVariables>
            <variable formalParameter="IN1"><connectionPointIn><connection refLocalId="1"/></connectionPointIn></variable>
            <variable formalParameter="IN2"><connectionPointIn><connection refLocalId="1"/></connectionPointIn></variable>
          </inputVariables><inOutVariables/>
          <outputVariables><variable formalParameter="OUT"><connectionPointOut/></variable></outputVariables>
        </block>
        <outVariable localId="3"><position x="100" y="0"/><connectionPointIn><connection refLocalId="2" formalParameter="OUT"/></connectionPointIn><expression>twice</expression></outVariable>
      </FBD></body>
    </pou>
  </pous></types>
  <instances><configurations><configuration name="config"><resource name="resource1">
    <pouInstance name="inst" typeName="prog"/>
  </resource></configuration></configurations></instances>
</project>
)";
  TempDir dir;
  const std::string file = dir.write("ext.xml", xml);
  Diagnostics d;
  port::PlcopenImportOptions opt;
  opt.sampling = "5ms";
  const auto r = port::plcopen_import(xml, file, opt, d);
  INFO(diag_text(d));
  REQUIRE(r.files.size() == 1);
  CHECK_THAT(diag_text(d), Catch::Contains("program instance 'inst' belongs to no task: it runs in a group of its own every 5ms"));
  CHECK_THAT(diag_text(d), Catch::Contains("external variable 'PyVar' is declared by no configuration"));
  CHECK_THAT(diag_text(d), Catch::Contains("output variable 'idle' is never written: it stays at its initial value 7"));
  const std::string chart = dir.write("c.xml", r.files[0].second);
  Diagnostics cd;
  const auto c = compile_file(chart, {}, cd);
  INFO(diag_text(cd));
  REQUIRE(c);
  CHECK(c->groups[0].period_ticks * c->base_clock_ns == 5'000'000);
  ImportRun run(c);
  run.set("PyVar", 21);
  run.cycle();
  CHECK(run.get("twice") == 42);  // a written program variable is an output to watch
  CHECK(run.get("idle") == 7);
}

namespace {

// A Beremiz-shape FBD program built from short descriptions, for the recipes' end-to-end test.
struct Fbd {
  std::string vars, body;
  int id = 0;
  int in(const std::string& expr) {
    const int n = ++id;
    body += fmt::format("<inVariable localId=\"{}\"><position x=\"0\" y=\"{}\"/><connectionPointOut/><expression>{}</expression></inVariable>\n",
                        n, n * 10, expr);
    return n;
  }
  // pins: formal=ref[.OUT] ; a formal starting with '!' is negated, with '^' a rising edge.
  int block(const std::string& type, const std::string& instance, const std::vector<std::pair<std::string, std::string>>& pins,
            const std::vector<std::string>& outs, bool negate_out = false) {
    std::string ins;
    for (auto [formal, ref] : pins) {
      std::string mod;
      if (formal[0] == '!') mod = " negated=\"true\"", formal = formal.substr(1);
      if (formal[0] == '^') mod = " edge=\"rising\"", formal = formal.substr(1);
      const auto dot = ref.find('.');
      const std::string conn = dot == std::string::npos ? fmt::format("<connection refLocalId=\"{}\"/>", ref)
                                                        : fmt::format("<connection refLocalId=\"{}\" formalParameter=\"{}\"/>",
                                                                      ref.substr(0, dot), ref.substr(dot + 1));
      ins += fmt::format("<variable formalParameter=\"{}\"{}><connectionPointIn>{}</connectionPointIn></variable>", formal, mod, conn);
    }
    std::string os;
    for (const auto& o : outs)
      os += fmt::format("<variable formalParameter=\"{}\"{}><connectionPointOut/></variable>", o, negate_out ? " negated=\"true\"" : "");
    const int n = ++id;
    body += fmt::format("<block localId=\"{}\" typeName=\"{}\"{} executionOrderId=\"0\"><position x=\"100\" y=\"{}\"/>"
                        "<inputVariables>{}</inputVariables><inOutVariables/><outputVariables>{}</outputVariables></block>\n",
                        n, type, instance.empty() ? "" : " instanceName=\"" + instance + "\"", n * 10, ins, os);
    if (!instance.empty()) vars += fmt::format("<variable name=\"{}\"><type><derived name=\"{}\"/></type></variable>", instance, type);
    return id;
  }
  void out(const std::string& var, const std::string& ref) {
    const auto dot = ref.find('.');
    const int n = ++id;
    body += fmt::format("<outVariable localId=\"{}\"><position x=\"300\" y=\"{}\"/><connectionPointIn><connection refLocalId=\"{}\" "
                        "formalParameter=\"{}\"/></connectionPointIn><expression>{}</expression></outVariable>\n",
                        n, n * 10, ref.substr(0, dot), ref.substr(dot + 1), var);
  }
  std::string project(const std::string& inputs, const std::string& outputs) const {
    return fmt::format(R"(<?xml version="1.0" encoding="utf-8"?>
<project xmlns="http://www.plcopen.org/xml/tc6_0201">
  <fileHeader companyName="Unknown" productName="Unnamed" productVersion="1" creationDateTime="2024-01-01T00:00:00"/>
  <contentHeader name="recipes"><coordinateInfo><fbd><scaling x="0" y="0"/></fbd><ld><scaling x="0" y="0"/></ld><sfc><scaling x="0" y="0"/></sfc></coordinateInfo></contentHeader>
  <types><dataTypes/><pous><pou name="prog" pouType="program">
    <interface><inputVars>{}</inputVars><outputVars>{}</outputVars><localVars>{}</localVars></interface>
    <body><FBD>
{}    </FBD></body>
  </pou></pous></types>
  <instances><configurations><configuration name="config"><resource name="resource1">
    <task name="task0" priority="0" interval="T#1ms"><pouInstance name="inst" typeName="prog"/></task>
  </resource></configuration></configurations></instances>
</project>
)",
                       inputs, outputs, vars, body);
  }
};

std::string decl(const std::string& names, const std::string& type) {
  std::string s;
  std::size_t k = 0;
  while (k <= names.size()) {
    const auto e = std::min(names.find(',', k), names.size());
    s += fmt::format("<variable name=\"{}\"><type><{}/></type></variable>", names.substr(k, e - k), type);
    k = e + 1;
  }
  return s;
}

}  // namespace

TEST_CASE("plcopen import: SR, F_TRIG, MUX, GE/LE/NE, a 5-input ADD, negated output and rising edge run as IEC says",
          "[port][plcopen]") {
  Fbd f;
  const int a = f.in("a"), b = f.in("b"), k = f.in("k");
  const int x1 = f.in("x1"), x2 = f.in("x2"), x3 = f.in("x3"), x4 = f.in("x4"), x5 = f.in("x5");
  auto s = [](int id) { return std::to_string(id); };
  const int sr = f.block("SR", "SR0", {{"S1", s(a)}, {"R", s(b)}}, {"Q1"});
  const int ft = f.block("F_TRIG", "F_TRIG0", {{"CLK", s(a)}}, {"Q"});
  const int mux = f.block("MUX", "", {{"K", s(k)}, {"IN0", s(x1)}, {"IN1", s(x2)}, {"IN2", s(x3)}}, {"OUT"});
  const int ge = f.block("GE", "", {{"IN1", s(x1)}, {"IN2", s(x2)}}, {"OUT"});
  const int le = f.block("LE", "", {{"IN1", s(x1)}, {"IN2", s(x2)}}, {"OUT"});
  const int ne = f.block("NE", "", {{"IN1", s(x1)}, {"IN2", s(x2)}}, {"OUT"});
  const int sum = f.block("ADD", "", {{"IN1", s(x1)}, {"IN2", s(x2)}, {"IN3", s(x3)}, {"IN4", s(x4)}, {"IN5", s(x5)}}, {"OUT"});
  const int nand = f.block("AND", "", {{"IN1", s(a)}, {"IN2", s(b)}}, {"OUT"}, true);
  const int rise = f.block("AND", "", {{"^IN1", s(a)}, {"!IN2", s(b)}}, {"OUT"});
  f.out("sr_q", s(sr) + ".Q1");
  f.out("fall", s(ft) + ".Q");
  f.out("mux", s(mux) + ".OUT");
  f.out("ge", s(ge) + ".OUT");
  f.out("le", s(le) + ".OUT");
  f.out("ne", s(ne) + ".OUT");
  f.out("sum5", s(sum) + ".OUT");
  f.out("nand", s(nand) + ".OUT");
  f.out("rise", s(rise) + ".OUT");
  const std::string xml = f.project(decl("a,b", "BOOL") + decl("k", "INT") + decl("x1,x2,x3,x4,x5", "REAL"),
                                    decl("sr_q,fall,ge,le,ne,nand,rise", "BOOL") + decl("mux,sum5", "REAL"));
  TempDir dir;
  const std::string file = dir.write("recipes.xml", xml);
  Diagnostics d;
  const auto r = port::plcopen_import(xml, file, {}, d);
  INFO(diag_text(d) << xml);
  REQUIRE(r.files.size() == 1);
  Diagnostics cd;
  const auto c = compile_file(dir.write("c.xml", r.files[0].second), {}, cd);
  INFO(diag_text(cd) << r.files[0].second);
  REQUIRE(c);
  ImportRun run(c);
  struct In {
    bool a, b;
    int k;
    float x[5];
  };
  // Rounding order matters for the sum: (((1e8 + 1) − 1e8) + 1) + 0.5 in float is 1.5.
  // The first cycle has CLK = FALSE: IEC's F_TRIG gives TRUE there (its M starts FALSE).
  const In seq[] = {{false, false, 0, {1, 2, 3, 4, 5}},
                    {true, false, 0, {1e8f, 1, -1e8f, 1, 0.5f}}, {true, true, 1, {2, 2, 3, 4, 5}},
                    {false, true, 2, {-0.0f, 0.0f, 7, 1, 1}},   {false, false, 3, {3, 1, 9, 0, 0}},
                    {true, false, 1, {1, 3, 9, 0, 0}},          {false, false, 2, {5, 5, 6, 0, 0}}};
  bool q1 = false, m_fall = false, m_rise = false;
  int cyc = 0;
  for (const auto& in : seq) {
    ++cyc;
    run.set("a", in.a);
    run.set("b", in.b);
    run.set("k", in.k);
    for (int j = 0; j < 5; ++j) run.set(fmt::format("x{}", j + 1), in.x[j]);
    run.cycle();
    // IEC 61131-3: SR Q1 := S1 OR (NOT R AND Q1); F_TRIG Q := NOT CLK AND NOT M, M := NOT CLK (M
    // FALSE at first); R_TRIG on an input.
    q1 = in.a || (!in.b && q1);
    const bool fall = !in.a && !m_fall;
    m_fall = !in.a;
    const bool edge = in.a && !m_rise;
    m_rise = in.a;
    float sum5 = in.x[0];
    for (int j = 1; j < 5; ++j) sum5 = sum5 + in.x[j];
    // MUX: K = 0 ... 2 selects; K = 3 is out of range (IEC: an error), where the chain gives IN0.
    const float selected = in.k >= 0 && in.k <= 2 ? in.x[in.k] : in.x[0];
    INFO("cycle " << cyc);
    CHECK(run.get("sr_q") == q1);
    CHECK(run.get("fall") == fall);
    CHECK(real_bits(run.get("mux")) == real_bits(selected));
    CHECK(run.get("ge") == (in.x[0] >= in.x[1]));  // -0.0 >= 0.0 and -0.0 == 0.0 in cycle 3
    CHECK(run.get("le") == (in.x[0] <= in.x[1]));
    CHECK(run.get("ne") == (in.x[0] != in.x[1]));
    CHECK(real_bits(run.get("sum5")) == real_bits(sum5));
    CHECK(run.get("nand") == !(in.a && in.b));
    CHECK(run.get("rise") == (edge && !in.b));
  }
}

TEST_CASE("plcopen: a foreign function block round trip, sub-charts as function blocks, is lossless", "[port][plcopen]") {
  TempDir dir;
  std::filesystem::create_directories(dir.file("one"));
  std::filesystem::create_directories(dir.file("two"));
  auto must = [](const CliResult& r) {
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
  };
  must(run_fbchart("import plcopen " + sample("user_fb.xml") + " -o " + dir.file("one/c.xml")));
  must(run_fbchart("export --to plcopen " + dir.file("one/c.xml") + " -o " + dir.file("one.plc.xml")));
  const std::string x1 = file_contents(dir.file("one.plc.xml"));
  // lag1 and lag2 as function blocks of their own, lag1's output wired to lag2's input.
  CHECK_THAT(x1, Catch::Contains("<pou name=\"Lag_cascade_lag1\" pouType=\"functionBlock\">"));
  CHECK_THAT(x1, Catch::Contains("typeName=\"Lag_cascade_lag2\" instanceName=\"lag2\""));
  must(run_fbchart("import plcopen " + dir.file("one.plc.xml") + " -o " + dir.file("two/c.xml")));
  CHECK(std::filesystem::exists(dir.file("two/Lag_cascade_lag2.xml")));
  must(run_fbchart("export --to plcopen " + dir.file("two/c.xml") + " -o " + dir.file("two.plc.xml")));
  CHECK(file_contents(dir.file("two.plc.xml")) == x1);
  // And it still computes the cascade: y2 after one cycle of u_in = 8 is 0.25 · 4.
  Diagnostics d;
  const auto c = compile_file(dir.file("two/c.xml"), {}, d);
  REQUIRE(c);
  ImportRun r(c);
  r.set("u_in", 8.0);
  r.cycle();
  CHECK(r.get("y1") == 4.0);
  CHECK(r.get("y2") == 1.0);
  const std::string xsd = source_dir() + "/../shared/plcopen/tc6_xml_v201.xsd";
  if (std::filesystem::exists(xsd) && std::system("xmllint --version >/dev/null 2>&1") == 0)
    CHECK(std::system(("xmllint --noout --schema " + xsd + " " + dir.file("one.plc.xml") + " 2>/dev/null").c_str()) == 0);
}

TEST_CASE("plcopen import: a modifier on a variable or a latching connector is refused, not dropped", "[port][plcopen]") {
  for (const std::string mod : {"outVariable negated", "inOutVariable negatedIn", "block storage"}) {
    INFO(mod);
    Fbd f;
    const int a = f.in("a");
    const int n = f.block("AND", "", {{"IN1", std::to_string(a)}, {"IN2", std::to_string(a)}}, {"OUT"});
    f.out("q", std::to_string(n) + ".OUT");
    std::string xml = f.project(decl("a", "BOOL"), decl("q", "BOOL"));
    const auto put = [&](const std::string& what, const std::string& attr) { xml.replace(xml.find(what), what.size(), what + attr); };
    if (mod == "outVariable negated") put("<outVariable localId=\"3\"", " negated=\"true\"");
    if (mod == "inOutVariable negatedIn") {
      xml.replace(xml.find("<outVariable"), 12, "<inOutVariable negatedIn=\"true\"");
      xml.replace(xml.find("</outVariable>"), 14, "<connectionPointOut/></inOutVariable>");
    }
    if (mod == "block storage") put("<variable formalParameter=\"IN2\"", " storage=\"set\"");
    Diagnostics d;
    const auto r = port::plcopen_import(xml, "mod.xml", {}, d);
    INFO(xml);
    CHECK(r.files.empty());
    CHECK_THAT(diag_text(d), Catch::Contains(mod == "block storage" ? "latching (set)" : "a modifier on a variable"));
  }
}

TEST_CASE("plcopen: BICO, units and docs survive export -> import -> export", "[port][plcopen]") {
  TempDir dir;
  const std::string chart = dir.write("bico.xml", R"(<chart name="bico" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="2ms"/></runtimeGroups>
  <parameters><param name="gain" value="0.5" unit="N·m·s/rad" doc="damping"/></parameters>
  <interface>
    <input name="omega_r" unit="rad/s" bico="r0063" doc="measured speed"/>
    <output name="T_set" unit="N·m" from="m.Y" bico="p1503" doc="torque setpoint"/>
  </interface>
  <blocks><block type="MUL" name="m"><pin name="X1" input="omega_r"/><pin name="X2" param="gain"/></block></blocks>
</chart>
)");
  auto r = run_fbchart("export --to plcopen " + chart + " -o " + dir.file("one.plc.xml"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string x1 = file_contents(dir.file("one.plc.xml"));
  CHECK_THAT(x1, Catch::Contains("<fbc:bico value=\"r0063\"/>") && Catch::Contains("<fbc:bico value=\"p1503\"/>"));
  r = run_fbchart("import plcopen " + dir.file("one.plc.xml") + " -o " + dir.file("back.xml"));
  REQUIRE(r.exit_code == 0);
  const std::string back = file_contents(dir.file("back.xml"));
  CHECK_THAT(back, Catch::Contains("<input name=\"omega_r\" type=\"REAL\" unit=\"rad/s\" default=\"0.0\" bico=\"r0063\" doc=\"measured speed\"/>"));
  CHECK_THAT(back, Catch::Contains("bico=\"p1503\" doc=\"torque setpoint\""));
  CHECK_THAT(back, Catch::Contains("<param name=\"gain\" type=\"REAL\" value=\"0.5\" unit=\"N·m·s/rad\" doc=\"damping\"/>"));
  r = run_fbchart("export --to plcopen " + dir.file("back.xml") + " -o " + dir.file("two.plc.xml"));
  REQUIRE(r.exit_code == 0);
  CHECK(file_contents(dir.file("two.plc.xml")) == x1);
}

TEST_CASE("plcopen import: variables no network uses are said, not dropped unseen", "[port][plcopen]") {
  // The Beremiz PI sample with an unused in-out variable and unused locals of a type fbchart has, of
  // one it has not and an array: the in-out one would have been part of the POU's interface.
  std::string text = file_contents(sample("beremiz_pi.xml"));
  const std::string locals = R"(          <localVars>
            <variable name="spare_real"><type><REAL/></type></variable>
            <variable name="spare_sint"><type><SINT/></type></variable>
            <variable name="spare_arr"><type><array><dimension lower="0" upper="3"/><baseType><REAL/></baseType></array></type></variable>
)";
  const std::string inout = R"(          <inOutVars>
            <variable name="io_spare"><type><REAL/></type></variable>
          </inOutVars>
)";
  const auto at_locals = text.find("          <localVars>\n");
  REQUIRE(at_locals != std::string::npos);
  text.replace(at_locals, std::string("          <localVars>\n").size(), locals);
  const auto at_outputs = text.find("          <outputVars>\n");
  REQUIRE(at_outputs != std::string::npos);
  text.insert(at_outputs, inout);
  Diagnostics d;
  const auto r = port::plcopen_import(text, "spare.xml", {}, d);
  const std::string said = diag_text(d);
  INFO(said);
  CHECK(d.error_count() == 0);
  CHECK_FALSE(r.files.empty());
  CHECK_THAT(said, Catch::Contains("spare.xml:35:13: warning: in-out variable 'io_spare': no network of POU "
                                   "'program0' uses it, so the chart leaves it out of its interface"));
  CHECK_THAT(said, Catch::Contains("spare.xml:45:13: note: POU 'program0': 3 local variable(s) no network uses, left "
                                   "out of the chart: spare_real (REAL), spare_sint (SINT), spare_arr (array or "
                                   "structure)"));
  // The sample as it is uses every variable it declares: nothing is said of it.
  Diagnostics clean;
  port::plcopen_import(file_contents(sample("beremiz_pi.xml")), "pi.xml", {}, clean);
  CHECK_THAT(diag_text(clean), !Catch::Contains("no network uses"));
}

namespace {

// A program y := MUL(x, k) whose elements spell the names as given (IEC names ignore case).
std::string mul_program(const std::string& x_read, const std::string& y_written) {
  return R"(<?xml version="1.0" encoding="utf-8"?>
<project xmlns="http://www.plcopen.org/xml/tc6_0201" xmlns:xhtml="http://www.w3.org/1999/xhtml">
<fileHeader companyName="x" productName="x" productVersion="1" creationDateTime="2024-01-01T00:00:00"/>
<contentHeader name="spelling"><coordinateInfo><fbd><scaling x="1" y="1"/></fbd><ld><scaling x="1" y="1"/></ld><sfc><scaling x="1" y="1"/></sfc></coordinateInfo></contentHeader>
<types><dataTypes/><pous><pou name="prog" pouType="program"><interface>
<inputVars><variable name="x"><type><REAL/></type></variable></inputVars>
<outputVars><variable name="y"><type><REAL/></type></variable></outputVars>
<localVars><variable name="k"><type><REAL/></type><initialValue><simpleValue value="2.5"/></initialValue></variable></localVars>
</interface><body><FBD>
<inVariable localId="1001"><position x="0" y="1"/><connectionPointOut/><expression>)" +
         x_read + R"(</expression></inVariable>
<inVariable localId="1002"><position x="0" y="2"/><connectionPointOut/><expression>K</expression></inVariable>
<block localId="1" typeName="MUL" executionOrderId="1"><position x="100" y="100"/><inputVariables><variable formalParameter="IN1"><connectionPointIn><connection refLocalId="1001"/></connectionPointIn></variable><variable formalParameter="IN2"><connectionPointIn><connection refLocalId="1002"/></connectionPointIn></variable></inputVariables><inOutVariables/><outputVariables><variable formalParameter="OUT"><connectionPointOut/></variable></outputVariables></block>
<outVariable localId="1003" executionOrderId="2"><position x="500" y="3"/><connectionPointIn><connection refLocalId="1" formalParameter="OUT"/></connectionPointIn><expression>)" +
         y_written + R"(</expression></outVariable>
</FBD></body></pou></pous></types><instances><configurations><configuration name="config"><resource name="resource1"><task name="task0" priority="0" interval="T#10ms"><pouInstance name="instance0" typeName="prog"/></task></resource></configuration></configurations></instances></project>
)";
}

}  // namespace

TEST_CASE("plcopen import: names are compared as IEC compares them, and an assignment to no variable is refused",
          "[port][plcopen]") {
  // X, K and Y name x, k and y: the product reaches y (it was dropped, y left at 0 with a warning).
  {
    Diagnostics d;
    const auto r = port::plcopen_import(mul_program("X", "Y"), "spelling.xml", {}, d);
    INFO(diag_text(d));
    REQUIRE(d.error_count() == 0);
    CHECK(d.warning_count() == 0);
    REQUIRE_FALSE(r.files.empty());
    TempDir dir;
    for (const auto& [file, text] : r.files) dir.write(file, text);
    Diagnostics c;
    const auto chart = compile_file(dir.file(r.files[0].first), {}, c);
    INFO(diag_text(c));
    REQUIRE(chart);
    ImportRun run(chart);
    run.set("x", 4.0);
    run.cycle();
    CHECK(run.get("y") == 10.0);
  }
  // An outVariable naming nothing declared: an error at it, as a read of such a name is.
  Diagnostics d;
  const auto r = port::plcopen_import(mul_program("x", "zzz"), "spelling.xml", {}, d);
  CHECK(d.error_count() == 1);
  CHECK_THAT(diag_text(d), Catch::Contains("spelling.xml:13:1: error: <outVariable> assigns 'zzz', which is no "
                                           "variable of POU 'prog' nor a global one; declare it"));
}

TEST_CASE("plcopen import: a function of operands of two types is refused at the block, as IEC refuses it",
          "[port][plcopen]") {
  std::string text = mul_program("x", "y");
  const std::string real_x = R"(<variable name="x"><type><REAL/></type></variable>)";
  REQUIRE(text.find(real_x) != std::string::npos);
  text.replace(text.find(real_x), real_x.size(), R"(<variable name="x"><type><INT/></type></variable>)");
  Diagnostics d;
  const auto r = port::plcopen_import(text, "mixed.xml", {}, d);
  INFO(diag_text(d));
  CHECK(r.files.empty());
  CHECK(d.error_count() == 1);
  CHECK_THAT(diag_text(d), Catch::Contains("mixed.xml:12:1: error: MUL: IN1 is INT and IN2 is REAL; IEC's MUL takes its "
                                           "inputs in one type: convert one first (INT_TO_REAL or REAL_TO_INT)"));
  CHECK_THAT(diag_text(d), !Catch::Contains("importer fault"));
}

TEST_CASE("plcopen import: a TIME variable on TON's PT becomes a parameter in ms, its value keeping its unit",
          "[port][plcopen][issue31]") {
  // DCC's time connectors are in ms: PT's TIME variable (T#50ms) is declared in ms, its value 0.05s.
  std::string text = fbc::testing::file_contents(fbc::testing::source_dir() + "/tests/port/plcopen/openplc_logic.xml");
  const std::string lit = "<expression>T#50ms</expression>";
  REQUIRE(text.find(lit) != std::string::npos);
  text.replace(text.find(lit), lit.size(), "<expression>delay</expression>");
  const std::string locals = "          <localVars>\n            <variable name=\"RS0\">";
  REQUIRE(text.find(locals) != std::string::npos);
  text.replace(text.find(locals), 0,
               "          <localVars>\n            <variable name=\"delay\">\n              <type>\n                <TIME/>\n"
               "              </type>\n              <initialValue>\n                <simpleValue value=\"T#50ms\"/>\n"
               "              </initialValue>\n            </variable>\n          </localVars>\n");
  fbc::testing::TempDir dir;
  const std::string file = dir.write("ton_var.xml", text);
  const auto r = fbc::testing::run_fbchart("import plcopen " + fbc::testing::quoted(file) + " -o " +
                                           fbc::testing::quoted(dir.file("chart.xml")));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string chart = fbc::testing::file_contents(dir.file("chart.xml"));
  CHECK_THAT(chart, Catch::Contains("<param name=\"delay\" type=\"REAL\" value=\"0.05s\" unit=\"ms\"/>") &&
                        Catch::Contains("<pin name=\"T\" param=\"delay\"/>"));
  CHECK(fbc::testing::run_fbchart("check " + fbc::testing::quoted(dir.file("chart.xml"))).exit_code == 0);
}
