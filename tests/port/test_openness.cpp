// The Openness export proved without TIA Portal: every script compiles against a C# stub of the DCC
// Openness API (tests/port/openness/stub, exactly the verified types and members) with Debian's
// mono C# compiler, the compiler rejects what it must, and the stub, run under mono, rebuilds from
// the script a chart that runs bit-identical to the original.
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "engine/compiler.hpp"
#include "engine/loader.hpp"
#include "engine/registry.hpp"
#include "runtime/port/nested.hpp"
#include "runtime/port/port_model.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;
namespace fs = std::filesystem;

namespace {

// The block types as the stub's library file has them (tests/port/openness/stub/Library.cs).
std::string block_library() {
  std::string o = "# fbchart's block registry, for the Openness stub: written by tests/port/test_openness.cpp\n";
  for (const BlockType* t : BlockRegistry::global().all()) {
    const port::GenericInputs g = port::generic_inputs(*t);
    o += fmt::format("block\t{}\t{}\t{}\t{}\n", t->name, t->dcc_standard ? "standard" : "simulation",
                     g.count ? port::kDccGenericDefault : 0, g.count);
    for (std::size_t k = 0; k < t->pins.size(); ++k) {
      const PinSpec& p = t->pins[k];
      const int gi = port::generic_index(g, k);
      o += fmt::format("pin\t{}\t{}\t{}\t{:.17g}\t{}\t{}\n", p.name, p.dir == PinDir::In ? "in" : "out", type_name(p.type),
                       p.init, p.unit.empty() ? "-" : std::string(p.unit), gi);
    }
  }
  return o;
}

// The stub, the harness and the block library, built once per test run.
// Two builds of the stub: `verified` declares exactly the members of openness-dcc.md's verified list
// (no Reading.cs, no GetAttribute), and every writer script is compiled against it; `stub` adds what
// the Openness reader and the hand-built models need beyond the list, and runs them all. Both have
// the same assembly name, so a script compiled against the first runs with the second.
struct Tools {
  TempDir dir;
  std::string stub, verified, harness, library;
};

Tools* make_tools() {
  auto x = std::make_unique<Tools>();
  const bool have = run_command("command -v mcs && command -v mono").exit_code == 0;
  INFO("the Openness tests need Debian's mono-mcs and mono-runtime (make setup installs them)");
  REQUIRE(have);
  const std::string src = source_dir() + "/tests/port/openness/";
  x->library = x->dir.write("blocks.tsv", block_library());
  x->stub = x->dir.file("OpennessStub.dll");
  x->harness = x->dir.file("FbchartOpennessHarness.exe");
  auto r = run_command(fmt::format("mcs -nologo -warnaserror+ -t:library -out:'{}' '{}'stub/*.cs", x->stub, src));
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  std::filesystem::create_directories(x->dir.file("verified"));
  x->verified = x->dir.file("verified/OpennessStub.dll");
  std::string files;
  for (const auto& e : std::filesystem::directory_iterator(src + "stub"))
    if (e.path().extension() == ".cs" && e.path().filename() != "Reading.cs") files += " '" + e.path().string() + "'";
  r = run_command(fmt::format("mcs -nologo -warnaserror+ -t:library -define:VERIFIED_ONLY -out:'{}'{}", x->verified, files));
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  r = run_command(fmt::format("mcs -nologo -warnaserror+ -t:exe -r:'{}' -out:'{}' '{}'harness/*.cs", x->stub, x->harness,
                              src));
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  return x.release();
}

const Tools& tools() {
  static const std::unique_ptr<Tools> t(make_tools());  // its folder goes when the tests end
  return *t;
}

// The Openness reader, written and compiled once: it holds no chart, only fbchart's block types.
const std::string& reader_dll() {
  static const std::string dll = [] {
    const std::string cs = tools().dir.file("FbchartReader.cs"), out = tools().dir.file("FbchartReader.dll");
    auto r = run_fbchart("export --to openness-reader -o " + cs);
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    r = run_command(fmt::format("mcs -nologo -warnaserror+ -t:library -r:'{}' -out:'{}' '{}'", tools().stub, out, cs));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    return out;
  }();
  return dll;
}

// What the reader cannot read, given as the writer's script has it (its RuntimeGroups table): every
// block's group and each group's sampling time, as the reader's arguments.
std::string group_args(const std::string& script) {
  const std::string text = file_contents(script);
  const std::regex row(R"re(new RuntimeGroup\("([^"]*)", "([^"]*)", (\d+), (\d+)L,)re");
  std::map<std::string, std::string> groups;
  std::string assign;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), row); it != std::sregex_iterator(); ++it) {
    groups[(*it)[3]] = (*it)[4];
    assign += fmt::format(" --assign {}/{}={}", (*it)[1].str(), (*it)[2].str(), (*it)[3].str());
  }
  std::string o;
  for (const auto& [n, ns] : groups) o += fmt::format(" --group {}={}ns", n, ns);
  return o + assign;
}

// A writer's script, against the stub of exactly the verified list.
CliResult compile_script(const std::string& cs, const std::string& dll) {
  return run_command(fmt::format("mcs -nologo -warnaserror+ -t:library -r:'{}' -out:'{}' '{}'", tools().verified, dll, cs));
}

CliResult run_harness(const std::string& dll, const std::string& out, const std::string& extra = "") {
  // mono finds the stub beside the harness; the script's folder is its own.
  fs::copy_file(tools().stub, fs::path(dll).parent_path() / "OpennessStub.dll", fs::copy_options::overwrite_existing);
  return run_command(fmt::format("mono '{}' --library '{}' --script '{}' --out '{}' --base-clock 125us {}", tools().harness,
                                 tools().library, dll, out, extra));
}

// A trace's lines but its comments, the column header without units: the units a chart infers
// depend on the units its parameters declare, which a chart read back from DCC may not have.
std::vector<std::string> data_lines(const std::string& file) {
  std::vector<std::string> v;
  std::istringstream in(file_contents(file));
  for (std::string l; std::getline(in, l);)
    if (l.rfind("#", 0) != 0) v.push_back(l);
  if (!v.empty()) v.front() = std::regex_replace(v.front(), std::regex(" \\[[^\\]]*\\]"), "");
  return v;
}

// Where two traces first differ ("" where they are equal): CHECK(a == b) of whole traces would
// print both, megabytes that Catch wraps for minutes.
std::string first_difference(const std::vector<std::string>& a, const std::vector<std::string>& b) {
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    if (a[k] != b[k]) return fmt::format("line {}: '{}' against '{}'", k + 1, a[k], b[k]);
  return a.size() == b.size() ? "" : fmt::format("{} lines against {}", a.size(), b.size());
}

// A shipped DCC chart to port: a chart of charts/deml, or the DCC sub-chart of an experiment.
struct Port {
  std::string chart, subchart;
};

std::vector<Port> shipped_ports() {
  std::vector<Port> v;
  for (const auto& f : {"charts/deml/deml.xml", "charts/deml/loads/linear.xml", "charts/deml/loads/pendulum.xml"})
    v.push_back({f, ""});
  std::vector<std::string> experiments;
  for (const auto& e : fs::directory_iterator(source_dir() + "/charts/experiments"))
    if (e.path().extension() == ".xml") experiments.push_back(e.path().filename().string());
  std::sort(experiments.begin(), experiments.end());
  for (const auto& f : experiments) {
    const std::string text = file_contents(source_dir() + "/charts/experiments/" + f);
    if (text.find("<subchart name=\"bench\"") != std::string::npos) v.push_back({"charts/experiments/" + f, "bench.dyn"});
    else if (text.find("<subchart name=\"dyn\"") != std::string::npos) v.push_back({"charts/experiments/" + f, "dyn"});
  }
  return v;
}

std::string chart_name(const std::string& path) {
  const std::string text = file_contents(source_dir() + "/" + path);
  std::smatch m;
  REQUIRE(std::regex_search(text, m, std::regex(R"(<chart name="(\w+)\")")));
  return m[1];
}

// The experiment with its DCC sub-chart replaced by the rebuilt one (values baked in: the
// experiment's <use> elements below it go).
std::string with_rebuilt(const Port& p, const std::string& rebuilt, const TempDir& dir) {
  std::string text = file_contents(source_dir() + "/" + p.chart);
  const std::string base = source_dir() + "/charts/experiments/";
  // The copy lives in a temporary folder: the experiment's real-load twin is named from where the original is.
  text = std::regex_replace(text, std::regex(R"re( real="([^"/][^"]*)")re"), " real=\"" + base + "$1\"");
  text = std::regex_replace(text, std::regex(R"(<use [^>]*/>)"), "");
  text = std::regex_replace(text, std::regex(R"(<use [^>]*>[\s\S]*?</use>)"), "");
  if (p.subchart == "bench.dyn") {
    text = std::regex_replace(text, std::regex(R"re(<subchart name="bench" file="bench.xml"([^>]*)>)re"),
                              "<subchart name=\"bench\" file=\"" + base + "bench.xml\"$1><use subchart=\"dyn\" file=\"" +
                                  rebuilt + "\"/>");
  } else {
    text = std::regex_replace(text, std::regex(R"re(<subchart name="dyn" file="[^"]*")re"),
                              "<subchart name=\"dyn\" file=\"" + rebuilt + "\"");
  }
  return dir.write("experiment.xml", text);
}

// Every block output of the chart (or of the blocks below `prefix`), for --trace.
std::string block_outputs(const std::string& chart, const std::string& prefix) {
  Diagnostics d;
  const auto c = compile_file(source_dir() + "/" + chart, {}, d);
  REQUIRE(c);
  std::string list;
  for (const auto& b : c->blocks) {
    if (b.name.rfind(prefix, 0) != 0) continue;
    for (const auto& p : b.type->pins)
      if (p.dir == PinDir::Out) list += (list.empty() ? "" : ",") + b.name + "." + std::string(p.name);
  }
  return list;
}

// Each interface signal of a chart file with its unit, "in omega_r rad/s".
std::vector<std::string> interface_units(const std::string& chart) {
  Diagnostics d;
  const auto c = compile_file(chart, {}, d);
  INFO(chart << "\n" << diag_text(d));
  REQUIRE(c);
  std::vector<std::string> v;
  for (const auto& s : c->inputs) v.push_back("in " + s.name + " " + s.unit);
  for (const auto& s : c->outputs) v.push_back("out " + s.name + " " + s.unit);
  std::sort(v.begin(), v.end());
  return v;
}

// Every block's comment in a chart file ("int_e: ∫e dt"), and with `nested` in the files it
// includes too, and its doc.
std::vector<std::string> comments(const std::string& chart, bool nested) {
  Diagnostics d;
  const auto doc = load_chart_file(chart, d);
  INFO(chart << "\n" << diag_text(d));
  REQUIRE(doc);
  std::vector<std::string> v{"chart: " + doc->doc};
  for (const auto& [at, b] : port::block_decls(*doc))
    if (!b->comment.empty() && (nested || std::get<0>(at) == std::get<0>(port::decl_key(doc->loc))))
      v.push_back(b->name + ": " + b->comment);
  std::sort(v.begin(), v.end());
  return v;
}

}  // namespace

TEST_CASE("openness: every shipped DCC chart's script compiles against the stub and rebuilds the chart bit-identical, "
          "the reader reads it back bit-identical too",
          "[port][openness]") {
  const auto ports = shipped_ports();
  REQUIRE(ports.size() >= 14);
  for (const auto& p : ports) {
    INFO(p.chart << (p.subchart.empty() ? "" : " --subchart " + p.subchart));
    TempDir dir;
    const std::string cs = dir.file("Port.cs"), dll = dir.file("Port.dll"), out = dir.file("rebuilt"),
                      read = dir.file("read");
    auto r = run_fbchart(fmt::format("export --to openness {} {} -o {}", p.chart,
                                     p.subchart.empty() ? "" : "--subchart " + p.subchart, cs));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    r = compile_script(cs, dll);
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    // One mono run: the script builds the model, the harness writes back what the stub holds, then the
    // reader reads the model through the API.
    r = run_harness(dll, out,
                    fmt::format("--read '{}' -- --out '{}' --base-clock 125us{}", reader_dll(), read, group_args(cs)));
    INFO(r.out << r.err);
    REQUIRE(r.exit_code == 0);
    CHECK(r.err.find("wrote no value") == std::string::npos);
    CHECK(r.err.find("warning") == std::string::npos);  // every block has its --assign
    const std::string name = p.subchart.empty() ? chart_name(p.chart) : "deml";
    const std::string rebuilt = out + "/" + name + ".xml", reread = read + "/" + name + ".xml";
    for (const auto& f : {rebuilt, reread}) {
      r = run_fbchart("check --strict " + f);
      INFO(f << "\n" << r.out << r.err << file_contents(f));
      REQUIRE(r.exit_code == 0);
    }
    // The top chart's interface keeps its units (the published connectors carry them), and its blocks
    // their comments and the chart its doc (Statement.Comment).
    const std::string ported = source_dir() + "/" + (p.subchart.empty() ? p.chart : std::string("charts/deml/deml.xml"));
    CHECK(interface_units(reread) == interface_units(ported));
    // (An experiment's DCC part has the experiment's load in it, not deml.xml's: its own blocks only.)
    CHECK(comments(reread, p.subchart.empty()) == comments(ported, p.subchart.empty()));

    // The same run, bit for bit: every block output of the ported chart, and the experiment's traces.
    std::string original = p.chart, again = rebuilt, trace;
    std::string duration = "--duration 2s";
    if (p.subchart.empty()) {
      trace = block_outputs(p.chart, "");
    } else {
      again = with_rebuilt(p, rebuilt, dir);
      trace = block_outputs(p.chart, p.subchart + ".");
      duration = "";
    }
    r = run_fbchart(fmt::format("run {} {} --trace {} --out {}", original, duration, trace, dir.file("a")));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    r = run_fbchart(fmt::format("run {} {} --trace {} --out {}", again, duration, trace, dir.file("b")));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const std::string read_again = p.subchart.empty() ? reread : with_rebuilt(p, reread, dir);
    r = run_fbchart(fmt::format("run {} {} --trace {} --out {}", read_again, duration, trace, dir.file("c")));
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto a = data_lines(dir.file("a/trace.csv")), b = data_lines(dir.file("b/trace.csv")),
               c = data_lines(dir.file("c/trace.csv"));
    REQUIRE(a.size() > 100);
    CHECK(first_difference(a, b) == "");
    CHECK(first_difference(a, c) == "");
  }
}

TEST_CASE("openness: the C# compiler rejects a misspelt member and a string where a float is wanted", "[port][openness]") {
  TempDir dir;
  const std::string cs = dir.file("Port.cs");
  REQUIRE(run_fbchart("export --to openness charts/deml/deml.xml -o " + cs).exit_code == 0);
  const std::string good = file_contents(cs);
  REQUIRE(compile_script(cs, dir.file("good.dll")).exit_code == 0);

  std::string bad = std::regex_replace(good, std::regex(R"(b\.Pins\.Find\(pin\))"), "b.Pins.Fnd(pin)");
  REQUIRE(bad != good);
  auto r = compile_script(dir.write("misspelt.cs", bad), dir.file("misspelt.dll"));
  CHECK(r.exit_code != 0);
  CHECK_THAT(r.out + r.err, Catch::Contains("error CS1061") && Catch::Contains("Fnd"));

  bad = std::regex_replace(good, std::regex(R"re(SetReal\((\d+), b_Jk, "X1", 0\.0112f\))re"), "SetReal($1, b_Jk, \"X1\", \"0.0112\")");
  REQUIRE(bad != good);
  r = compile_script(dir.write("string.cs", bad), dir.file("string.dll"));
  CHECK(r.exit_code != 0);
  CHECK_THAT(r.out + r.err, Catch::Contains("error CS1503") && Catch::Contains("`string' expression to type `float'"));

  bad = std::regex_replace(good, std::regex(R"re(SetReal\((\d+), b_Jk, "X1", 0\.0112f\))re"), "SetReal($1, b_Jk, \"X1\", 0.0112)");
  r = compile_script(dir.write("double.cs", bad), dir.file("double.dll"));
  CHECK(r.exit_code != 0);  // a double literal is no REAL either
  CHECK_THAT(r.out + r.err, Catch::Contains("`double' expression to type `float'"));
}

TEST_CASE("openness: the script checks for DCC on the drive object, the stub refuses what DCC would", "[port][openness]") {
  TempDir dir;
  const std::string cs = dir.file("Port.cs"), dll = dir.file("Port.dll");
  REQUIRE(run_fbchart("export --to openness charts/deml/loads/linear.xml -o " + cs).exit_code == 0);
  REQUIRE(compile_script(cs, dll).exit_code == 0);
  auto r = run_harness(dll, dir.file("none"), "--no-dcc");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("the drive object has no DCC"));

  // A script whose 100th step writes a double to a REAL connector: the first failure stops the
  // rebuild, names its step and the ones left undone, and the rollback leaves no chart behind.
  std::string text = file_contents(cs);
  const std::regex hundredth(R"re(SetReal\((\d+), ([a-z_A-Z0-9]+), ("[A-Z0-9]+"), ([-0-9.e]+)f\);)re");
  std::smatch m;
  std::string::const_iterator from = text.cbegin();
  std::string victim;
  while (std::regex_search(from, text.cend(), m, hundredth)) {
    if (std::stoi(m[1]) >= 5) {
      victim = m[0];
      break;
    }
    from = m.suffix().first;
  }
  REQUIRE(!victim.empty());
  const std::string step = m[1], block = m[2], pin = m[3];
  text.replace(text.find(victim), victim.size(),
               fmt::format("At({}); Pin({}, {}).Value = (double){}f;", step, block, pin, m[4].str()));
  REQUIRE(compile_script(dir.write("Bad.cs", text), dir.file("Bad.dll")).exit_code == 0);
  r = run_harness(dir.file("Bad.dll"), dir.file("bad"));
  INFO(r.err);
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains(fmt::format("fbchart port: step {} of ", std::stoi(step) + 1)) &&
                        Catch::Contains("DccInvalidValueException") &&
                        Catch::Contains("a REAL connector takes a Single, not Double"));
  CHECK_THAT(r.err, Catch::Contains("fbchart port: not done, as they follow it") &&
                        Catch::Contains("fbchart port: rolled back: the drive object is as it was before"));
  CHECK_FALSE(std::filesystem::exists(dir.file("bad")));  // the harness found nothing to write back
}

TEST_CASE("openness: refuses what DCC cannot run, at its file:line:column, --subchart exports an experiment's DCC part",
          "[port][openness]") {
  auto r = run_fbchart("export --to openness charts/experiments/fig13.xml");
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK_THAT(r.err, Catch::Matches(R"([\s\S]*charts/experiments/bench\.xml:\d+:\d+: error: [^\n]*S120_INDUCTION[\s\S]*)"));
  CHECK_THAT(r.err, Catch::Contains("[non-dcc-block]"));

  TempDir dir;
  const std::string lreal = dir.write("lreal.xml", R"(<chart name="lr" baseClock="250us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters><param name="g" type="LREAL" value="2"/></parameters>
  <blocks><block type="MUL" name="m"><pin name="X1" value="1"/></block></blocks>
</chart>
)");
  r = run_fbchart("export --to openness " + lreal);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("lreal.xml:3:") && Catch::Contains("[lreal]"));

  r = run_fbchart("export --to openness charts/experiments/fig13.xml --subchart bench.dyn");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(std::regex_search(r.out, std::regex(R"(SetReal\(\d+, b_load_ball, "X2", 1\.5f\);  // parameter load\.mem)")));  // fig13's pendulum
  CHECK_THAT(r.out, Catch::Contains("--subchart bench.dyn"));
  CHECK(r.out == run_fbchart("export --to openness charts/experiments/fig13.xml --subchart bench.dyn").out);
  r = run_fbchart("export --to port-sheet charts/experiments/fig13.xml --subchart bench.dyn");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("1.5 (parameter load.mem)"));
  r = run_fbchart("export --to plcopen charts/experiments/fig13.xml --subchart bench.dyn");
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("typeName=\"DCC_SIN\""));
  r = run_fbchart("export --to openness charts/experiments/fig13.xml --subchart bench.nothing");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("has no sub-chart 'nothing'; it has 'dyn'"));
}

TEST_CASE("openness: the port sheet's manual steps are the script's, and only runtime groups are left", "[port][openness]") {
  const auto cs = run_fbchart("export --to openness charts/deml/deml.xml").out;
  const auto md = run_fbchart("export --to port-sheet charts/deml/deml.xml").out;
  std::smatch m;
  REQUIRE(std::regex_search(cs, m, std::regex(R"(static readonly string\[\] ManualSteps =\s*\{([\s\S]*?)\};)")));
  std::vector<std::string> steps;
  const std::string body = m[1];
  const std::regex item(R"re(\s*"((?:[^"\\]|\\.)*)",)re");
  for (auto it = std::sregex_iterator(body.begin(), body.end(), item); it != std::sregex_iterator(); ++it)
    steps.push_back((*it)[1]);
  REQUIRE(steps.size() == 2);  // was 47: naming, interconnections and run sequence are the script's now
  for (std::size_t k = 0; k < steps.size(); ++k) CHECK_THAT(md, Catch::Contains(fmt::format("{}. {}", k + 1, steps[k])));
  CHECK_THAT(steps[0], Catch::Contains("runtime group 1 to 1 ms"));
}

TEST_CASE("openness reader: the program is the same each time and knows fbchart's DCC block types", "[port][openness]") {
  const auto r = run_fbchart("export --to openness-reader");
  REQUIRE(r.exit_code == 0);
  CHECK(r.out == run_fbchart("export --to openness-reader").out);
  CHECK_THAT(r.out, Catch::Contains("public static int Run(DriveObject driveObject, string[] args)"));
  for (const BlockType* t : BlockRegistry::global().all())
    CHECK((r.out.find(fmt::format("{{ \"{}\", new[]", t->name)) != std::string::npos) == t->dcc_standard);
  CHECK_THAT(r.out, Catch::Contains(R"({ "PT1", new[] { I("X", "REAL", "", 0), I("T", "REAL", "ms", 0))"));
  auto e = run_fbchart("export --to openness-reader charts/deml/deml.xml");
  CHECK(e.exit_code == 2);
  CHECK_THAT(e.err, Catch::Contains("takes no chart"));
  e = run_fbchart("export --to openness");
  CHECK(e.exit_code == 2);
  CHECK_THAT(e.err, Catch::Contains("which chart?"));
}

TEST_CASE("openness reader: a model built by hand (re-sequenced, nested two deep, a block type fbchart lacks)",
          "[port][openness]") {
  TempDir dir;
  // The stub's library with one block type fbchart does not have.
  const std::string library = dir.write("blocks.tsv", file_contents(tools().library) +
                                                          "block\tXYZ\tstandard\t0\t0\n"
                                                          "pin\tX\tin\tREAL\t0\t-\t0\n"
                                                          "pin\tY\tout\tREAL\t0\t-\t0\n");
  const std::string dll = dir.file("HandBuilt.dll");
  auto r = compile_script(source_dir() + "/tests/port/openness/models/HandBuilt.cs", dll);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  fs::copy_file(tools().stub, dir.file("OpennessStub.dll"));
  auto read = [&](const std::string& args) {
    return run_command(fmt::format("mono '{}' --library '{}' --script '{}' --read '{}' -- {}", tools().harness, library, dll,
                                   reader_dll(), args));
  };
  const std::string groups = "--group 1=1ms --group 2=4ms --assign hand/a=1 --assign hand/b=1 --assign hand/mid=1 "
                             "--assign hand/mid/inner=2 --bico-sink p1503 --bico-sink p1070";

  // The chart with the block type fbchart lacks stops the import, naming it with its connectors.
  r = read("--out " + dir.file("all") + " " + groups);
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.err, Catch::Contains("fbchart read: odd/f: DCC block type XYZ, which fbchart does not have; connectors: "
                                    "X (input, REAL), Y (output, REAL)"));
  CHECK_THAT(r.err, Catch::Contains("chart odd not written") && Catch::Contains("--placeholders"));
  CHECK(fs::exists(dir.file("all/hand.xml")));
  CHECK(!fs::exists(dir.file("all/odd.xml")));

  // hand: in run sequence, nested two deep, every binding as built.
  r = read("--chart hand --out " + dir.file("hand") + " " + groups);
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("warning: 1 block(s) of chart hand are in no --assign: they run in the default group 1"));
  const std::string top = file_contents(dir.file("hand/hand.xml")), mid = file_contents(dir.file("hand/hand.mid.xml")),
                    inner = file_contents(dir.file("hand/hand.mid.inner.xml"));
  INFO(top << mid << inner);
  const auto at = [&](const std::string& text, const std::string& s) { return text.find(s); };
  CHECK(at(top, "name=\"a\"") < at(top, "<subchart name=\"mid\""));
  CHECK(at(top, "<subchart name=\"mid\"") < at(top, "name=\"b\""));
  CHECK(at(top, "name=\"b\"") < at(top, "name=\"c\""));
  CHECK(at(mid, "name=\"m1\"") < at(mid, "<subchart name=\"inner\""));
  CHECK(at(mid, "<subchart name=\"inner\"") < at(mid, "name=\"m2\""));
  CHECK_THAT(top, Catch::Contains("<pin name=\"X1\" value=\"1.5\"/>") && Catch::Contains("<pin name=\"X2\" input=\"u\"/>") &&
                      Catch::Contains("<pin name=\"X3\" from=\"c.Y\" feedback=\"true\"/>") &&
                      !Catch::Contains("name=\"X4\""));
  CHECK_THAT(top, Catch::Contains("<input name=\"u\" type=\"REAL\" doc=\"drive speed\" default=\"0.5\" bico=\"r0063\"/>"));
  CHECK_THAT(top, Catch::Contains("<output name=\"w\" type=\"REAL\" doc=\"deep output\" from=\"mid.i2_Y\" bico=\"p1503\"/>"));
  CHECK_THAT(top, Catch::Contains("<output name=\"v\" type=\"REAL\" from=\"c.Y\"/>"));
  CHECK_THAT(top, Catch::Contains("<pin name=\"x_mid\" from=\"a.Y\"/>") && Catch::Contains("<pin name=\"u\" input=\"u\"/>"));
  CHECK_THAT(top, Catch::Contains("<!-- runtime group 1: the default group, as no assign argument names this block or its chart"));
  CHECK_THAT(top, Catch::Contains("<!-- runtime group 1: by the argument assign hand/a=1 (not read from DCC) -->"));
  CHECK_THAT(mid, Catch::Contains("<pin name=\"T\" value=\"0.0040000001899898052ms\"/>  <!-- DCC gives the unit 'sec'"));
  CHECK_THAT(mid, Catch::Contains("<output name=\"y_mid\" type=\"REAL\" from=\"m2.Y\"/>"));
  CHECK_THAT(mid, Catch::Contains("<pin name=\"X1\" from=\"inner.y_in\"/>"));
  CHECK_THAT(inner, Catch::Contains("<input name=\"x_in\" type=\"REAL\" default=\"0\"/>") &&
                        Catch::Contains("<output name=\"y_in\" type=\"REAL\" doc=\"i1's output\" from=\"i1.Y\"/>"));
  CHECK_THAT(inner, Catch::Contains("<block type=\"SUB\" name=\"i1\" group=\"2\">") &&
                        Catch::Contains("<output name=\"i2_Y\" type=\"REAL\" from=\"i2.Y\"/>"));
  r = run_fbchart("check --strict " + dir.file("hand/hand.xml"));
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  r = run_fbchart(fmt::format("run {} --duration 50ms --trace a.Y,c.Y,mid.inner.i2.Y --out {}", dir.file("hand/hand.xml"),
                              dir.file("run")));
  INFO(r.err);
  CHECK(r.exit_code == 0);

  // With --placeholders the lacking type is written, and check names it (once) instead of computing anything.
  r = read("--chart odd --placeholders --out " + dir.file("odd"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.err, Catch::Contains("written as a placeholder"));
  CHECK_THAT(file_contents(dir.file("odd/odd.xml")), Catch::Contains("<block type=\"XYZ\" name=\"f\" group=\"1\" placeholder=\"DCC block type XYZ\">"));
  // What the reader writes is valid chart XML, placeholder included.
  for (const auto& f : {"hand/hand.xml", "hand/hand.mid.xml", "hand/hand.mid.inner.xml", "odd/odd.xml"}) {
    const auto x = run_command(fmt::format("xmllint --noout --schema '{}/docs/chart.xsd' '{}'", source_dir(), dir.file(f)));
    INFO(f << ": " << x.err);
    CHECK(x.exit_code == 0);
  }
  r = run_fbchart("check " + dir.file("odd/odd.xml"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("<block> 'f' is a placeholder for DCC block type XYZ (type 'XYZ'), which fbchart does "
                                    "not have"));
  CHECK_THAT(r.err, !Catch::Contains("no block or sub-chart") && Catch::Contains("1 error(s)"));

  // A type the program cannot read: it says how to give it.
  r = read("--chart odd --type-attribute Kind --type odd/f=ADD --out " + dir.file("none"));
  CHECK(r.exit_code == 3);
  CHECK_THAT(r.err, Catch::Contains("odd/g: the block's type cannot be read (attribute 'Kind'); give it with --type odd/g=TYPE"));
  CHECK_THAT(r.err, Catch::Contains("odd/f (ADD): DCC's block has a connector X fbchart's ADD lacks"));

  // What is there already stays unless --force, and nothing of the chart is written then.
  const std::string again = dir.file("hand/hand.xml");
  const std::string before = file_contents(again);
  dir.write("hand/hand.mid.xml", "mine");
  r = read("--chart hand --out " + dir.file("hand") + " " + groups);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("is there already; give --force to overwrite it (nothing was written)"));
  CHECK(file_contents(dir.file("hand/hand.mid.xml")) == "mine");
  r = read("--chart hand --force --out " + dir.file("hand") + " " + groups);
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK(file_contents(again) == before);
  CHECK_THAT(file_contents(dir.file("hand/hand.mid.xml")), Catch::Contains("<chart name=\"mid\""));
  CHECK_FALSE(fs::exists(dir.file("hand/hand.mid.xml.part")));

  // Arguments that name nothing, or say a thing twice, are refused before anything is read.
  const std::string fresh = " --out " + dir.file("args");
  for (const auto& [args, why] : std::vector<std::pair<std::string, std::string>>{
           {"--chart hand --group 1=1ms --assign nope=1", "--assign nope: the drive object has no chart nope; it has: "},
           {"--chart hand --group 1=1ms --assign hand/zz=1", "--assign hand/zz: chart hand has no sub-chart or block hand/zz"},
           {"--chart hand --group 1=1ms --group 1=2ms", "--group 1 is given twice"},
           {"--chart hand --group 1=1ms --assign hand/a=1 --assign hand/a=1", "--assign hand/a is given twice"},
           {"--chart hand --group 1=1ms --bogus", "unknown argument --bogus; the arguments are --out,"}}) {
    r = read(args + fresh);
    INFO(args << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(why));
    CHECK_FALSE(fs::exists(dir.file("args/hand.xml")));
  }
}

TEST_CASE("openness: DCC's name rule applies to a block's own name in its nested sub-chart, not the flattened one",
          "[port][openness]") {
  TempDir dir;
  const auto inner = [&](const std::string& block) {
    dir.write("inner.xml", R"(<chart name="inner" baseClock="250us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface><input name="u"/><output name="y" from=")" + block + R"(.Y"/></interface>
  <blocks><block type="MUL" name=")" + block + R"(" group="1"><pin name="X1" input="u"/><pin name="X2" value="2"/></block></blocks>
</chart>)");
  };
  const std::string top = dir.write("top.xml", R"(<chart name="top" baseClock="250us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <interface><input name="w"/><output name="t" from="longinstance.y"/></interface>
  <blocks><subchart name="longinstance" file="inner.xml"><pin name="u" input="w"/></subchart></blocks>
</chart>)");
  inner("friction12");  // 10 characters; flattened, longinstance_friction12 has 23
  auto r = run_fbchart("export --to openness " + top + " -o " + dir.file("a.cs"));
  INFO(r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(file_contents(dir.file("a.cs")), Catch::Contains("c_top_longinstance, \"friction12\", \"MUL\");") &&
                                                  Catch::Contains("\"top/longinstance\", \"friction12\", 1,"));
  // The flattened exports still check the flattened name.
  r = run_fbchart("lint --dcc " + top);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.out + r.err, Catch::Contains("DCC instance name 'longinstance_friction12' has 23 characters"));
  inner("friction_of_bench");  // 17 characters of its own
  r = run_fbchart("export --to openness " + top + " -o " + dir.file("b.cs"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("DCC instance name 'friction_of_bench' has 17 characters"));
  CHECK_FALSE(std::filesystem::exists(dir.file("b.cs")));
}

TEST_CASE("openness: a failure at any call of deml.xml's script leaves the drive object as it was, or it is complete",
          "[port][openness][issue32]") {
  // Issue 32: the stub makes the n-th API call throw (a DccException, an
  // EngineeringTargetInvocationException or another exception in turn), for every n, and models the
  // stale DriveObject; the harness compares the whole model after each run with the one before and
  // the one a run without fault builds.
  TempDir dir;
  const std::string cs = dir.file("Port.cs"), dll = dir.file("Port.dll");
  auto r = run_fbchart("export --to openness charts/deml/deml.xml --bico omega_r=r0063 --bico Tl_ref=p1503 -o " + cs);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  REQUIRE(compile_script(cs, dll).exit_code == 0);
  r = run_harness(dll, "", "--fault-sweep");
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  const std::regex summary(R"(fault sweep: (\d+) API calls, \d+ runs with one of them failing: (\d+) left the drive )"
                           R"(object as it began, (\d+) complete, 0 wrong)");
  std::smatch m;
  REQUIRE(std::regex_search(r.out, m, summary));
  const int calls = std::stoi(m[1]), began = std::stoi(m[2]), complete = std::stoi(m[3]);
  CHECK(calls > 300);  // every block, value, connection, publish and BICO, and the pre-flight's look-ups
  CHECK(began + complete == calls);
  CHECK(began > complete);  // only a failure among the last reads after the last write can leave it whole
  // Without a fault: the chart's own parameters and the two BICO sinks it names, nothing else.
  r = run_harness(dll, dir.file("whole"));
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string top = file_contents(dir.file("whole/deml.xml"));
  CHECK_THAT(top, Catch::Contains("bico=\"r0063\"") && Catch::Contains("bico=\"p1503\""));
}

TEST_CASE("openness: the pre-flight writes nothing and lists every problem",
          "[port][openness][issue32]") {
  TempDir dir;
  const std::string cs = dir.file("Port.cs"), dll = dir.file("Port.dll");
  REQUIRE(run_fbchart("export --to openness charts/deml/deml.xml --bico Tl_ref=p1503 -o " + cs).exit_code == 0);
  REQUIRE(compile_script(cs, dll).exit_code == 0);
  // A DCB library the drive object does not have: nothing can be checked, nothing is written.
  auto r = run_harness(dll, dir.file("none"), "--dcb-library Nowhere");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("fbchart port: pre-flight: 1 problem(s); nothing was written:") &&
                        Catch::Contains("the drive object has no DCB library Nowhere"));
  CHECK_FALSE(std::filesystem::exists(dir.file("none")));
  // A block type the library lacks is named before anything is built.
  std::string text = file_contents(cs);
  text = std::regex_replace(text, std::regex(R"re(BlockTypes = \{ "ADD")re"), "BlockTypes = { \"ADD\", \"NOPE\"");
  REQUIRE(compile_script(dir.write("Nope.cs", text), dir.file("Nope.dll")).exit_code == 0);
  r = run_harness(dir.file("Nope.dll"), dir.file("nope"));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("block type NOPE is in none of the DCB libraries named"));
  // A chart of the same name: a pre-flight problem, unless replace, which deletes it first and says so.
  r = run_harness(dll, dir.file("taken"), "--existing deml");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("the drive object has a chart deml already: delete it, or call Recreate with "
                                    "replace = true"));
  r = run_harness(dll, dir.file("replaced"), "--existing deml --replace");
  INFO(r.err);
  CHECK(r.exit_code == 0);  // the harness found one chart, the new one
  CHECK_THAT(r.out, Catch::Contains("fbchart port: replace: deleted the chart deml that was there"));
  CHECK_THAT(file_contents(dir.file("replaced/deml.xml")), Catch::Contains("<block type=\"INT\" name=\"int_e\""));
}
