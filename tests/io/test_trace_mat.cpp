// trace.mat (--format mat, issue 17), read back with libmatio on its own and held against the
// trace.csv of the same chart: the same signals, units, provenance and values, bit for bit.
#include <catch2/catch.hpp>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <matio.h>

#include "runtime/io/trace_mat.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;
namespace fs = std::filesystem;

namespace {

// MATLAB's char data (UTF-16 code units, or UTF-8 bytes) as UTF-8.
std::string char_text(const matvar_t* v) {
  REQUIRE(v != nullptr);
  REQUIRE(v->class_type == MAT_C_CHAR);
  if (v->nbytes == 0 || !v->data) return "";
  if (v->data_type == MAT_T_UTF8 || v->data_type == MAT_T_UINT8)
    return std::string(static_cast<const char*>(v->data), v->nbytes);
  REQUIRE((v->data_type == MAT_T_UINT16 || v->data_type == MAT_T_UTF16));
  const auto* u = static_cast<const std::uint16_t*>(v->data);
  std::string s;
  for (std::size_t k = 0; k < v->nbytes / 2; ++k) {
    char32_t cp = u[k];
    if (cp >= 0xD800 && cp < 0xDC00 && k + 1 < v->nbytes / 2) cp = 0x10000 + ((cp - 0xD800) << 10) + (u[++k] - 0xDC00);
    if (cp < 0x80) {
      s += static_cast<char>(cp);
    } else if (cp < 0x800) {
      s += static_cast<char>(0xC0 | (cp >> 6));
      s += static_cast<char>(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
      s += static_cast<char>(0xE0 | (cp >> 12));
      s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      s += static_cast<char>(0x80 | (cp & 0x3F));
    } else {
      s += static_cast<char>(0xF0 | (cp >> 18));
      s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      s += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }
  return s;
}

// A MAT-file as libmatio reads it.
class MatFile {
 public:
  explicit MatFile(const std::string& path) : mat_(Mat_Open(path.c_str(), MAT_ACC_RDONLY)) { REQUIRE(mat_); }
  ~MatFile() { Mat_Close(mat_); }
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;

  enum mat_ft version() const { return Mat_GetVersion(mat_); }
  std::set<std::string> names() const {
    std::set<std::string> n;
    Mat_Rewind(mat_);
    while (matvar_t* v = Mat_VarReadNextInfo(mat_)) {
      n.insert(v->name);
      Mat_VarFree(v);
    }
    return n;
  }
  // An N×1 double.
  std::vector<double> column(const std::string& name) const {
    const Var v = read(name, MAT_C_DOUBLE);
    REQUIRE(v->dims[1] == 1);
    const auto* d = static_cast<const double*>(v->data);
    return std::vector<double>(d, d + v->dims[0]);
  }
  // An M×1 cell of char.
  std::vector<std::string> cell(const std::string& name) const {
    const Var v = read(name, MAT_C_CELL);
    REQUIRE(v->dims[1] == 1);
    std::vector<std::string> texts;
    for (std::size_t k = 0; k < v->dims[0]; ++k)
      texts.push_back(char_text(Mat_VarGetCell(v.get(), static_cast<int>(k))));
    return texts;
  }
  // A 1×K char.
  std::string text(const std::string& name) const {
    const Var v = read(name, MAT_C_CHAR);
    REQUIRE(v->dims[0] == 1);
    return char_text(v.get());
  }

 private:
  struct Free {
    void operator()(matvar_t* v) const { Mat_VarFree(v); }
  };
  using Var = std::unique_ptr<matvar_t, Free>;
  // A two-dimensional variable of class `c`.
  Var read(const std::string& name, matio_classes c) const {
    Var v(Mat_VarRead(mat_, name.c_str()));
    INFO("variable " << name);
    REQUIRE(v);
    REQUIRE(v->class_type == c);
    REQUIRE(v->rank == 2);
    return v;
  }
  mat_t* mat_;
};

// trace.csv as text: its '#' lines (without the '# '), the header's names and units, each column's fields.
struct CsvText {
  std::vector<std::string> comments, names, units;
  std::vector<std::vector<std::string>> columns;  // time first
};

CsvText csv_text(const std::string& path) {
  CsvText t;
  std::istringstream in(file_contents(path));
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) {
      t.comments.push_back(line.substr(2));
      continue;
    }
    const auto fields = split_at(line, ',');
    if (header) {
      header = false;
      t.columns.resize(fields.size());
      for (std::size_t k = 1; k < fields.size(); ++k) {
        const auto open = fields[k].rfind(" [");
        t.names.push_back(open == std::string::npos ? fields[k] : fields[k].substr(0, open));
        t.units.push_back(open == std::string::npos ? "" : fields[k].substr(open + 2, fields[k].size() - open - 3));
      }
      continue;
    }
    REQUIRE(fields.size() == t.columns.size());
    for (std::size_t k = 0; k < fields.size(); ++k) t.columns[k].push_back(fields[k]);
  }
  return t;
}

std::string joined_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (std::size_t k = 0; k < lines.size(); ++k) s += (k ? "\n" : "") + lines[k];
  return s;
}

// The double a CSV field stands for, as its signal's type was written: a REAL as a float (its shortest
// decimal), widened; anything else as a double.
double csv_value(const std::string& field, bool real) {
  char* end = nullptr;
  const double v = real ? static_cast<double>(std::strtof(field.c_str(), &end)) : std::strtod(field.c_str(), &end);
  REQUIRE(end == field.c_str() + field.size());
  return v;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Every variable of `mat` against `csv`: the names, units, provenance and each value, bit for bit.
// `reals`: the signals of type REAL (the CSV writes those with float precision).
void check_against_csv(const MatFile& mat, const CsvText& csv, const std::set<std::string>& reals) {
  CHECK(mat.version() == MAT_FT_MAT5);
  const std::vector<std::string> variables = mat.cell("variables");
  CHECK(mat.cell("signals") == csv.names);
  CHECK(mat.cell("units") == csv.units);
  CHECK(mat.text("provenance") == joined_lines(csv.comments));
  REQUIRE(variables.size() == csv.names.size());
  std::set<std::string> expected = {"time", "signals", "variables", "units", "provenance"};
  expected.insert(variables.begin(), variables.end());
  CHECK(mat.names() == expected);
  CHECK(expected.size() == 5 + csv.names.size());  // every signal a variable of its own
  const std::regex identifier("[A-Za-z][A-Za-z0-9_]{0,62}");
  for (std::size_t c = 0; c <= variables.size(); ++c) {
    const std::string name = c == 0 ? "time" : variables[c - 1];
    INFO("column " << c << ": " << name);
    CHECK(std::regex_match(name, identifier));
    const std::vector<double> values = mat.column(name);
    REQUIRE(values.size() == csv.columns[c].size());
    const bool real = c > 0 && reals.count(csv.names[c - 1]);
    for (std::size_t r = 0; r < values.size(); ++r) {
      INFO("row " << r << ": '" << csv.columns[c][r] << "', " << values[r]);
      CHECK(same_bits(values[r], csv_value(csv.columns[c][r], real)));
    }
  }
}

}  // namespace

TEST_CASE("fbchart run --format mat: trace.mat holds trace.csv's signals, units, provenance and values", "[mat][cli]") {
  TempDir tmp;
  // fig13's speeds are REAL (rpm), its torques LREAL (N·m), `saturated` a BOOL, Ts a REAL parameter (s); the
  // dotted names need mapping.
  const std::string args = "run charts/experiments/fig13.xml --duration 1500ms --sample 2ms --set Ts=2ms "
                           "--trace n_set,n_r,T_dut,T_dyno,saturated,bench.dyn.limit.Y,bench.dyn.limit.QU,Ts";
  const std::set<std::string> reals = {"n_set", "n_r", "bench.dyn.limit.Y", "Ts"};
  const auto csv_run = run_fbchart(args + " --out '" + tmp.file("csv") + "'");
  INFO(csv_run.err);
  REQUIRE(csv_run.exit_code == 0);
  const auto mat_run = run_fbchart(args + " --format mat --out '" + tmp.file("mat") + "'");
  INFO(mat_run.err);
  REQUIRE(mat_run.exit_code == 0);
  CHECK(mat_run.out.find("rows to " + tmp.file("mat") + "/trace.mat\n") != std::string::npos);
  // Instead of trace.csv; the summary and the plot as ever.
  CHECK_FALSE(fs::exists(tmp.file("mat/trace.csv")));
  CHECK_FALSE(fs::exists(tmp.file("csv/trace.mat")));
  CHECK(file_contents(tmp.file("mat/summary.csv")) == file_contents(tmp.file("csv/summary.csv")));
  CHECK(file_contents(tmp.file("mat/plot.svg")) == file_contents(tmp.file("csv/plot.svg")));

  const CsvText csv = csv_text(tmp.file("csv/trace.csv"));
  REQUIRE(csv.columns.size() == 9);
  CHECK(csv.columns[0].size() == 750);
  CHECK(csv.units[3] == "N·m");  // T_dyno: UTF-8 text, UTF-16 in the file
  const MatFile mat(tmp.file("mat/trace.mat"));
  check_against_csv(mat, csv, reals);
  CHECK(mat.cell("variables")[5] == "bench_dyn_limit_Y");

  SECTION("both formats at once: the same two files") {
    const auto both = run_fbchart(args + " --format csv,mat --out '" + tmp.file("both") + "'");
    INFO(both.err);
    REQUIRE(both.exit_code == 0);
    CHECK(both.out.find(" and " + tmp.file("both") + "/trace.mat\n") != std::string::npos);
    CHECK(file_contents(tmp.file("both/trace.csv")) == file_contents(tmp.file("csv/trace.csv")));
    CHECK(file_contents(tmp.file("both/trace.mat")) == file_contents(tmp.file("mat/trace.mat")));  // no date in it
  }
  SECTION("a set replaces its family whole: a csv run over a mat run leaves no trace.mat") {
    REQUIRE(run_fbchart(args + " --force --out '" + tmp.file("mat") + "'").exit_code == 0);
    CHECK(fs::exists(tmp.file("mat/trace.csv")));
    CHECK_FALSE(fs::exists(tmp.file("mat/trace.mat")));
  }
  SECTION("fbchart plot names a trace.mat for what it is") {
    const auto r = run_fbchart("plot '" + tmp.file("mat/trace.mat") + "' --out '" + tmp.file("p.svg") + "'");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("a MATLAB MAT-file; fbchart reads traces as CSV: run with --format csv,mat") != std::string::npos);
  }
  SECTION("Python's scipy reads it too, where it is installed") {
    if (std::system("/usr/bin/python3 -c 'import scipy.io' >/dev/null 2>&1") != 0) {
      WARN("python3-scipy is not installed: trace.mat is checked with libmatio only");
      return;
    }
    const auto r = run_command("/usr/bin/python3 -c \"import scipy.io as s; m = s.loadmat('" +
                               tmp.file("mat/trace.mat") +
                               "'); print(m['time'].shape[0], repr(float(m['T_dut'][-1, 0])))\"");
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const double last = std::strtod(csv.columns[3].back().c_str(), nullptr);
    CHECK(r.out.rfind("750 ", 0) == 0);
    CHECK(std::strtod(r.out.substr(4).c_str(), nullptr) == last);
  }
}

TEST_CASE("fbchart run --format mat: a run stopped by a fault keeps its rows up to there, marked incomplete",
          "[mat][cli]") {
  TempDir tmp;
  // A flywheel accelerated by 1 N·m (α = 100 rad/s²) is stopped at its bound W_MAX = 1.234 rad/s; OMEGA is an LREAL.
  const std::string chart = tmp.write("runaway.xml", R"(<chart name="runaway" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <blocks>
    <block type="LOAD_FLYWHEEL" name="fly">
      <pin name="T_M" value="1"/><pin name="J_EM" value="0.01"/><pin name="B_EM" value="0"/>
      <pin name="W_MAX" value="1.234"/>
    </block>
  </blocks>
</chart>
)");
  const std::string args = "run '" + chart + "' --trace fly.OMEGA,fly.FAULT";
  REQUIRE(run_fbchart(args + " --out '" + tmp.file("csv") + "'").exit_code == 1);
  const auto r = run_fbchart(args + " --format mat --out '" + tmp.file("mat") + "'");
  CHECK(r.exit_code == 1);
  const CsvText csv = csv_text(tmp.file("csv/trace.csv"));
  REQUIRE_FALSE(csv.columns[0].empty());
  CHECK(csv.columns[0].size() < 1000);  // fewer rows than the 1 s planned
  CHECK(csv.comments.back().rfind("status: incomplete: numeric fault", 0) == 0);
  check_against_csv(MatFile(tmp.file("mat/trace.mat")), csv, {});
}

TEST_CASE("fbchart run --format mat: names mapped to MATLAB variables, unique, the originals kept", "[mat][cli]") {
  TempDir tmp;
  // "ramp.Y" and the output "ramp_Y" meet as ramp_Y; outputs named like the file's own variable or a keyword.
  const std::string chart = tmp.write("names.xml", R"(<chart name="names" baseClock="1ms">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters><param name="rate" value="2" unit="rad/s"/></parameters>
  <interface>
    <output name="ramp_Y" unit="rad/s" from="ramp.Y"/>
    <output name="time" unit="rad/s" from="ramp.Y"/>
    <output name="end" unit="rad/s" from="ramp.Y"/>
  </interface>
  <blocks>
    <block type="INT" name="ramp"><pin name="X" param="rate"/><pin name="TI" value="1s"/></block>
  </blocks>
</chart>
)");
  const std::string args = "run '" + chart + "' --duration 20ms --trace ramp.Y,ramp_Y,time,end,ramp.QU,rate";
  REQUIRE(run_fbchart(args + " --out '" + tmp.file("csv") + "'").exit_code == 0);
  const auto r = run_fbchart(args + " --format mat --out '" + tmp.file("mat") + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const MatFile mat(tmp.file("mat/trace.mat"));
  const std::vector<std::string> variables = mat.cell("variables");
  CHECK(variables == mat_variable_names({"ramp.Y", "ramp_Y", "time", "end", "ramp.QU", "rate"}));
  check_against_csv(mat, csv_text(tmp.file("csv/trace.csv")), {"ramp.Y", "ramp_Y", "time", "end", "rate"});
}

TEST_CASE("mat_variable_names: valid, unique, at most 63 characters, the same every time", "[mat]") {
  const std::string long_name = "block_with_a_really_long_name_that_goes_on_and_on_and_on_and_on.OUTPUT";
  const std::vector<std::string> in = {"dyn.limit.QU", "dyn_limit_QU", "dyn.limit_QU", "omega_r", "n_r", "2x",
                                       "_hidden",      "ω_r",          "time",         "signals", "for",  long_name,
                                       long_name + "2"};
  const std::vector<std::string> out = mat_variable_names(in);
  REQUIRE(out.size() == in.size());
  CHECK(out == mat_variable_names(in));
  const std::regex identifier("[A-Za-z][A-Za-z0-9_]{0,62}");
  std::set<std::string> seen = {"time", "signals", "variables", "units", "provenance", "for", "end", "if"};
  for (std::size_t k = 0; k < in.size(); ++k) {
    INFO(in[k] << " -> " << out[k]);
    CHECK(std::regex_match(out[k], identifier));
    CHECK(seen.insert(out[k]).second);  // neither an earlier one's, the file's own, nor a keyword
  }
  // As the header says (runtime/io/trace_mat.hpp): the first keeps its name, a later one gets "_2", "_3"...
  CHECK(out[0] == "dyn_limit_QU");
  CHECK(out[1] == "dyn_limit_QU_2");
  CHECK(out[2] == "dyn_limit_QU_3");
  CHECK(out[3] == "omega_r");
  CHECK(out[5] == "x2x");
  CHECK(out[6] == "x_hidden");
  CHECK(out[7] == "x__r");  // one '_' for the ω
  CHECK(out[8] == "time_2");
  CHECK(out[9] == "signals_2");
  CHECK(out[10] == "for_2");
  CHECK(out[11] == long_name.substr(0, 63));
  CHECK(out[12] == long_name.substr(0, 61) + "_2");  // the same 63 characters: a suffix within them
}

TEST_CASE("fbchart run --format: what it refuses, before the run", "[mat][cli]") {
  TempDir tmp;
  const std::string chart = tmp.write("ramp.xml", kRampChart);
  SECTION("an unknown format, with the accepted ones") {
    const auto r = run_fbchart("run '" + chart + "' --format xlsx --out '" + tmp.file("out") + "'");
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("error: --format xlsx: no such trace format; accepted: csv, mat (a MATLAB v5 file), or both "
                     "as csv,mat") != std::string::npos);
    CHECK_FALSE(fs::exists(tmp.file("out")));
  }
  SECTION("a trace longer than a MAT v5 variable holds") {
    // 300 000 s at 1 ms: 3e8 rows of 8 bytes, 2.4 GB a column; a run of 1.2e9 ticks would take minutes.
    const auto start = std::chrono::steady_clock::now();
    const auto r = run_fbchart("run '" + chart + "' --format mat --duration 300000s --sample 1ms --out '" +
                               tmp.file("out") + "'");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    CHECK(r.exit_code == 2);
    CHECK(r.err.find("error: --format mat: the trace would have 300000000 rows, each signal's column 2.4 GB; a "
                     "MATLAB v5 file holds at most " +
                     std::to_string(kMatMaxRows) + " rows") != std::string::npos);
    CHECK(r.err.find("--sample") != std::string::npos);
    CHECK(r.out.find("ran '") == std::string::npos);
    CHECK(seconds < 30);
    CHECK_FALSE(fs::exists(tmp.file("out")));
    CHECK(kMatMaxRows * 8 + 120 <= kMatVariableBytes);  // a column with its headers within MATLAB's 2^31 - 1 bytes
    CHECK((kMatMaxRows + 1) * 8 + 120 > kMatVariableBytes);
  }
}

TEST_CASE("write_trace_mat: a full disk is an error, never a short file", "[mat][output]") {
  TempDir tmp;
  const fs::path disk = tmp.path() / "disk";
  const SmallDisk small(disk, "1m");
  if (!small.mounted()) {
    WARN("a small tmpfs cannot be mounted here (needs root): the full-disk case is not run");
    return;
  }
  // 200 000 rows: 1.6 MB a column, more than the 1 MB there is.
  std::vector<double> time(200'000), w(200'000);
  for (std::size_t k = 0; k < time.size(); ++k) {
    time[k] = static_cast<double>(k) / 1e3;
    w[k] = 2.0 * time[k];
  }
  MatTrace t;
  t.rows = time.size();
  t.time = time.data();
  t.columns.push_back({"w", "rad/s", w.data()});
  t.provenance = "fbchart test";
  std::string why;
  CHECK_FALSE(write_trace_mat((disk / "trace.mat").string(), t, &why));
  INFO(why);
  CHECK(why.rfind("No space left on device", 0) == 0);

  // A small one fits, and is whole.
  fs::remove(disk / "trace.mat");
  t.rows = 1000;
  REQUIRE(write_trace_mat((disk / "small.mat").string(), t, &why));
  const MatFile mat((disk / "small.mat").string());
  CHECK(mat.column("w") == std::vector<double>(w.begin(), w.begin() + 1000));
}

TEST_CASE("fbchart twin --format csv,mat: twin.mat holds twin.csv's columns", "[mat][cli]") {
  TempDir tmp;
  const auto r = run_fbchart("twin charts/experiments/fig13.xml --format csv,mat --out '" + tmp.file("twin") + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find("/twin.csv, twin.mat, twin_summary.csv, twin.svg\n") != std::string::npos);
  const CsvText csv = csv_text(tmp.file("twin/twin.csv"));
  CHECK(csv.names == std::vector<std::string>{"n_emulated", "n_real", "T_dut_emulated", "T_dut_real"});
  check_against_csv(MatFile(tmp.file("twin/twin.mat")), csv, {});  // computed in double, written as doubles
}
