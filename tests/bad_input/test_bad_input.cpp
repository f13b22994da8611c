// The bad-input corpus (tests/bad_input/, format in docs/hardening.md): every
// broken chart, file and argument through the real fbchart binary, with its
// exact first diagnostic and exit code; no crash, no hang, no partial output.
// Cases that need a huge file or file permissions are generated here.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "tests/support/chart_fixture.hpp"

using namespace fbc::testing;
namespace fs = std::filesystem;

namespace {

const std::string kCorpus = "tests/bad_input";  // relative to the source folder, where fbchart runs

// Hang guard only: every case finishes in well under a second (a few under
// the sanitizers); a case that reaches this is a hang.
constexpr int kTimeoutSeconds = 60;
constexpr int kExitTimeout = 124;  // timeout(1)

struct Run {
  int exit_code = -1;  // the process's exit status; 128 + n when it died of signal n
  std::string out, err;
};

// fbchart `args` in the source folder under timeout(1).
// `before`: shell commands run first (a ulimit for this run only).
Run run_guarded(const std::string& args, const std::string& before = "") {
  TempDir tmp;
  const std::string out = tmp.file("stdout"), err = tmp.file("stderr");
  const std::string cmd = "cd '" + source_dir() + "' && " + before + "timeout -k 5 " + std::to_string(kTimeoutSeconds) + " '" +
                          std::string(FBCHART_BINARY) + "' " + args + " >'" + out + "' 2>'" + err + "' </dev/null";
  const int status = std::system(cmd.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = file_contents(out);
  r.err = file_contents(err);
  return r;
}

// The line a case is judged by: the first error on stderr, or, for a case
// that succeeds, the first line on stdout.
std::string first_diagnostic(const Run& r) {
  if (r.exit_code == 0) {
    const auto l = lines_of(r.out);
    return l.empty() ? "" : l.front();
  }
  for (const auto& l : lines_of(r.err))
    if (l.rfind("error: ", 0) == 0 || l.find(": error: ") != std::string::npos) return l;
  const auto l = lines_of(r.err);
  return l.empty() ? "" : l.front();
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size()) s.replace(p, from.size(), to);
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(' ');
  const auto b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

struct Case {
  int line = 0;  // in expected.txt
  std::string file, args, expect;
  int exit_code = 0;
};

// expected.txt: `file | exit | arguments | first diagnostic`; $FILE is
// tests/bad_input/<file>, $OUT a fresh output folder; arguments "(none)" runs
// fbchart without any.
std::vector<Case> read_manifest() {
  std::ifstream in(source_dir() + "/" + kCorpus + "/expected.txt");
  REQUIRE(in);
  std::vector<Case> cases;
  int n = 0;
  for (std::string l; std::getline(in, l);) {
    ++n;
    if (l.empty() || l[0] == '#') continue;
    std::vector<std::string> f;
    for (int k = 0; k < 3; ++k) {
      const auto bar = l.find(" | ");
      INFO("expected.txt:" << n << ": " << l);
      REQUIRE(bar != std::string::npos);
      f.push_back(trim(l.substr(0, bar)));
      l = l.substr(bar + 3);
    }
    Case c;
    c.line = n;
    c.file = f[0];
    c.exit_code = std::stoi(f[1]);
    c.args = f[2];
    c.expect = l;
    cases.push_back(std::move(c));
  }
  return cases;
}

// What a failed run may leave in its --out folder: nothing, or at most the empty folder.
void check_no_output(const fs::path& out) {
  std::error_code ec;
  if (!fs::is_directory(out, ec)) return;
  std::vector<std::string> left;
  for (const auto& e : fs::recursive_directory_iterator(out, ec)) left.push_back(e.path().filename().string());
  INFO("left in --out: " << ::Catch::Detail::stringify(left));
  CHECK(left.empty());
}

void check_no_crash_no_hang(const Run& r) {
  INFO("stderr:\n" << r.err.substr(0, 4000));
  CHECK(r.exit_code != kExitTimeout);  // a hang
  CHECK(r.exit_code < 128);            // a signal: crash, abort, sanitizer
  CHECK(r.err.find("Sanitizer") == std::string::npos);
  CHECK(r.err.find("runtime error") == std::string::npos);
}

// A generated chart: one group, `blocks` inside <blocks>.
std::string chart_with(const std::string& blocks, const std::string& chart_attrs = "") {
  return "<chart name=\"big\" baseClock=\"125us\"" + chart_attrs +
         ">\n<runtimeGroups><group number=\"1\" sampling=\"1ms\"/></runtimeGroups>\n<blocks>\n" + blocks +
         "</blocks>\n</chart>\n";
}

bool running_as_root() { return geteuid() == 0; }

}  // namespace

TEST_CASE("bad-input corpus: exact first diagnostic and exit code, no crash, hang or partial output",
          "[bad_input]") {
  const auto cases = read_manifest();
  CHECK(cases.size() >= 60);
  for (const Case& c : cases) {
    DYNAMIC_SECTION("expected.txt:" << c.line << " " << c.file << " (" << c.args << ")") {
      TempDir tmp;
      const fs::path out = tmp.path() / "out";
      const std::string file = kCorpus + "/" + c.file;
      std::string args = c.args == "(none)" ? "" : c.args, expect = c.expect;
      replace_all(args, "$FILE", file);
      replace_all(args, "$OUT", out.string());
      replace_all(expect, "$FILE", file);
      replace_all(expect, "$OUT", out.string());
      const Run r = run_guarded(args);
      INFO("fbchart " << args << "\nstdout:\n" << r.out.substr(0, 2000) << "\nstderr:\n" << r.err.substr(0, 4000));
      check_no_crash_no_hang(r);
      CHECK(r.exit_code == c.exit_code);
      CHECK(first_diagnostic(r) == expect);
      if (r.exit_code != 0) check_no_output(out);
      if (r.exit_code == 0 && args.find("run ") == 0) CHECK(fs::is_regular_file(out / "trace.csv"));
    }
  }
}

TEST_CASE("bad-input corpus: every chart file in the folder has a case", "[bad_input]") {
  std::set<std::string> listed;
  for (const auto& c : read_manifest()) listed.insert(c.file);
  for (const auto& e : fs::directory_iterator(source_dir() + "/" + kCorpus)) {
    if (e.path().extension() != ".xml") continue;
    INFO(e.path().filename().string() << " is in tests/bad_input/ but not in expected.txt");
    CHECK(listed.count(e.path().filename().string()) == 1);
  }
}

TEST_CASE("bad input: an unreadable chart file", "[bad_input]") {
  TempDir tmp;
  const std::string path = tmp.write("locked.xml", chart_with("<block type=\"ADD\" name=\"a\"/>\n"));
  fs::permissions(path, fs::perms::none);
  if (running_as_root()) {
    WARN("running as root: file permissions do not apply, skipping the unreadable-file case");
    return;
  }
  const Run r = run_guarded("check '" + path + "'");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 2);
  CHECK(first_diagnostic(r) == path + ": error: cannot read chart file '" + path + "': not a readable file");
}

TEST_CASE("bad input: an unwritable output folder leaves nothing behind", "[bad_input]") {
  TempDir tmp;
  const fs::path out = tmp.path() / "locked";
  fs::create_directories(out);
  fs::permissions(out, fs::perms::owner_read | fs::perms::owner_exec);
  if (running_as_root()) {
    WARN("running as root: folder permissions do not apply, skipping the unwritable-folder case");
    return;
  }
  const Run r = run_guarded("run " + kCorpus + "/run_small.xml --duration 10ms --out '" + out.string() + "'");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 1);
  CHECK(first_diagnostic(r) == "error: output folder '" + out.string() + "' is not writable");
  check_no_output(out);
}

TEST_CASE("bad input: an output folder under an unreadable folder", "[bad_input]") {
  TempDir tmp;
  const fs::path locked = tmp.path() / "locked";
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::none);
  if (running_as_root()) {
    WARN("running as root: folder permissions do not apply, skipping the unreachable-folder case");
    return;
  }
  const Run r = run_guarded("run " + kCorpus + "/run_small.xml --duration 10ms --out '" + (locked / "out").string() + "'");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 1);
  CHECK_THAT(first_diagnostic(r), Catch::StartsWith("error: cannot create output folder '" + (locked / "out").string() + "': "));
}

// Huge inputs are generated, not committed. The hang guard is the only clock.
TEST_CASE("bad input: 200 000 blocks in one chart", "[bad_input]") {
  TempDir tmp;
  std::string blocks = "<block type=\"ADD\" name=\"b0\"/>\n";
  for (int k = 1; k < 200'000; ++k)
    blocks += "<block type=\"ADD\" name=\"b" + std::to_string(k) + "\"><pin name=\"X1\" from=\"b" +
              std::to_string(k - 1) + ".Y\"/></block>\n";
  const std::string path = tmp.write("many.xml", chart_with(blocks));
  const Run r = run_guarded("check '" + path + "'");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 0);
  CHECK(first_diagnostic(r) == "ok: chart 'big': 200000 blocks, 1 runtime group(s), base clock 125 µs");
}

TEST_CASE("bad input: out of memory is reported (exit 1), not an abort", "[bad_input]") {
#if defined(__SANITIZE_ADDRESS__)
  WARN("under AddressSanitizer a memory limit (ulimit -v) cannot be set: not run");
#else
  TempDir tmp;
  std::string blocks;
  for (int k = 0; k < 200'000; ++k) blocks += "<block type=\"ADD\" name=\"b" + std::to_string(k) + "\"/>\n";
  const std::string path = tmp.write("many.xml", chart_with(blocks));
  // 60 MB of address space: fbchart starts, the 13 MB chart's parse does not fit.
  const Run r = run_guarded("check '" + path + "'", "ulimit -v 60000; ");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 1);
  CHECK(first_diagnostic(r) == "error: out of memory in 'fbchart check'; nothing was published. Try a smaller chart");
#endif
}

// Only the first Diagnostics::kMaxShown errors are shown; the rest are counted.
void check_capped(const Run& r, const std::string& path, int errors) {
  const auto l = lines_of(r.err);
  REQUIRE(l.size() >= 2);
  CHECK(l.size() == 102);  // 100 shown, the note, the summary
  CHECK(l[l.size() - 2] == "note: " + std::to_string(errors - 100) + " more error(s) and warning(s) not shown");
  CHECK(l.back() == path + ": " + std::to_string(errors) + " error(s), 0 warning(s)");
}

TEST_CASE("bad input: 200 000 blocks, each with a wrong connection", "[bad_input]") {
  TempDir tmp;
  std::string blocks;
  for (int k = 0; k < 200'000; ++k)
    blocks += "<block type=\"ADD\" name=\"b" + std::to_string(k) + "\"><pin name=\"X1\" from=\"n" + std::to_string(k) +
              ".Y\"/></block>\n";
  const std::string path = tmp.write("wrong.xml", chart_with(blocks));
  const Run r = run_guarded("check '" + path + "'");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 2);
  CHECK(first_diagnostic(r) == path + ":4:44: error: b0.X1 (ADD REAL): from=\"n0.Y\": no block or sub-chart 'n0' in "
                                      "chart 'big'; did you mean 'b0'?");
  check_capped(r, path, 200'000);
}

TEST_CASE("bad input: 100 000 unknown attributes on one element", "[bad_input]") {
  TempDir tmp;
  std::string attrs;
  for (int k = 0; k < 100'000; ++k) attrs += " u" + std::to_string(k) + "=\"1\"";
  const std::string path = tmp.write("attrs.xml", chart_with("<block type=\"ADD\" name=\"a\"" + attrs + "/>\n"));
  const Run r = run_guarded("check '" + path + "'");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 2);
  CHECK(first_diagnostic(r) == path + ":4:28: error: <block>: unknown attribute 'u0'; valid: 'type', 'name', 'group', "
                                      "'seq', 'comment', 'placeholder'");
  check_capped(r, path, 100'000);
}

TEST_CASE("bad input: 100 000 runtime groups, one block in each, then each group defined twice", "[bad_input]") {
  // Each group's run sequence once cost a pass over the whole chart, and each <group> a scan of those
  // before it: 35 s to check (docs/hardening.md, "Limits").
  TempDir tmp;
  std::string groups, blocks;
  for (int k = 1; k <= 100'000; ++k) {
    groups += "<group number=\"" + std::to_string(k) + "\" sampling=\"1ms\"/>\n";
    blocks += "<block type=\"ADD\" name=\"b" + std::to_string(k) + "\" group=\"" + std::to_string(k) + "\"/>\n";
  }
  const auto chart = [&](const std::string& g) {
    return "<chart name=\"groups\" baseClock=\"125us\">\n<runtimeGroups>\n" + g + "</runtimeGroups>\n<blocks>\n" +
           blocks + "</blocks>\n</chart>\n";
  };
  const std::string path = tmp.write("groups.xml", chart(groups));
  Run r = run_guarded("check '" + path + "'");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 0);
  CHECK(first_diagnostic(r) == "ok: chart 'groups': 100000 blocks, 100000 runtime group(s), base clock 125 µs");
  const std::string twice = tmp.write("twice.xml", chart(groups + groups));
  r = run_guarded("check '" + twice + "'");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 2);
  CHECK(first_diagnostic(r) ==
        twice + ":100003:1: error: <group>: runtime group 1 is defined twice (first at " + twice + ":3:1)");
  check_capped(r, twice, 100'000);
}

TEST_CASE("bad input: 50 unknown --trace names on a 200 000-block chart, each with its hint", "[bad_input]") {
  TempDir tmp;
  std::string blocks;
  for (int k = 0; k < 200'000; ++k) blocks += "<block type=\"ADD\" name=\"b" + std::to_string(k) + "\"/>\n";
  const std::string path = tmp.write("many.xml", chart_with(blocks));
  std::string names = "b7.Y";
  for (int k = 0; k < 50; ++k) names += ",b" + std::to_string(k * 3999) + ".YY";
  const Run r = run_guarded("run '" + path + "' --duration 1ms --trace " + names + " --out '" + tmp.file("out") + "'");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 2);
  const auto l = lines_of(r.err);
  REQUIRE(l.size() == 50);
  CHECK(l[1] == "error: --trace b3999.YY: no such signal in chart 'big'; did you mean 'b3999.Y'?");
}

TEST_CASE("bad input: 200 000 blocks each reading the next (feedback warnings), --strict", "[bad_input]") {
  TempDir tmp;
  std::string blocks;
  for (int k = 0; k < 200'000; ++k)
    blocks += "<block type=\"ADD\" name=\"b" + std::to_string(k) + "\"><pin name=\"X1\" from=\"b" +
              std::to_string(k + 1) + ".Y\"/></block>\n";
  blocks += "<block type=\"ADD\" name=\"b200000\"/>\n";
  const std::string path = tmp.write("backwards.xml", chart_with(blocks));
  const Run r = run_guarded("check --strict '" + path + "'");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 2);
  CHECK(first_diagnostic(r) == path + ":4:29: error: b0.X1 reads b1 of the previous cycle: 'b1' runs after 'b0' in "
                                      "group 1 (one-cycle delay); move it earlier or use order=\"dataflow\"");
  check_capped(r, path, 200'000);
}

TEST_CASE("bad input: a 50 MB attribute", "[bad_input]") {
  TempDir tmp;
  const std::string big(50'000'000, 'x');
  SECTION("in a comment: fine") {
    const std::string path = tmp.write("comment.xml", chart_with("<block type=\"ADD\" name=\"a\" comment=\"" + big + "\"/>\n"));
    const Run r = run_guarded("check '" + path + "'");
    check_no_crash_no_hang(r);
    CHECK(r.exit_code == 0);
    CHECK(first_diagnostic(r) == "ok: chart 'big': 1 blocks, 1 runtime group(s), base clock 125 µs");
  }
  SECTION("as a name: the message is cut") {
    const std::string path = tmp.write("name.xml", chart_with("<block type=\"ADD\" name=\"-" + big + "\"/>\n"));
    const Run r = run_guarded("check '" + path + "'");
    check_no_crash_no_hang(r);
    CHECK(r.exit_code == 2);
    const std::string first = first_diagnostic(r);
    CHECK_THAT(first, Catch::StartsWith(path + ":4:19: error: <block>: '-xxxxxxxx"));
    CHECK_THAT(first, Catch::Contains("xxx... (") && Catch::EndsWith(" bytes cut)"));
    CHECK(r.err.size() < 2000);
  }
}

TEST_CASE("bad input: 100 000 pins on one block", "[bad_input]") {
  TempDir tmp;
  std::string pins;
  for (int k = 0; k < 100'000; ++k) pins += "<pin name=\"P" + std::to_string(k) + "\" value=\"1\"/>";
  const std::string path = tmp.write("pins.xml", chart_with("<block type=\"ADD\" name=\"a\">" + pins + "</block>\n"));
  const Run r = run_guarded("check '" + path + "'");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 2);
  CHECK(first_diagnostic(r) == path + ":4:28: error: <pin> a.P0: ADD has no connector 'P0'; valid: 'X1', 'X2', 'X3', "
                                      "'X4', 'Y'");
  check_capped(r, path, 100'000);
}

TEST_CASE("bad input: a device or a FIFO as a chart is no file to read", "[bad_input]") {
  TempDir tmp;
  const std::string fifo = tmp.file("fifo.xml");
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  for (const std::string& path : {std::string("/dev/zero"), fifo}) {
    DYNAMIC_SECTION((path == fifo ? "a FIFO" : path)) {  // a fixed name: the FIFO's folder differs per run
      const Run r = run_guarded("check '" + path + "'");
      check_no_crash_no_hang(r);
      CHECK(r.exit_code == 2);
      CHECK(first_diagnostic(r) ==
            path + ": error: cannot read chart file '" + path + "': not a regular file (a device, FIFO or socket)");
    }
  }
}

TEST_CASE("bad input: links to nothing, a loop of links, a folder: each named as what it is", "[bad_input]") {
  TempDir tmp;
  std::filesystem::create_symlink("nothing.xml", tmp.path() / "dangling.xml");
  std::filesystem::create_symlink("loop_b.xml", tmp.path() / "loop_a.xml");
  std::filesystem::create_symlink("loop_a.xml", tmp.path() / "loop_b.xml");
  std::filesystem::create_directory(tmp.path() / "folder.xml");
  for (const auto& [name, why] : {std::pair{"dangling.xml", "a symbolic link to nothing"},
                                  std::pair{"loop_a.xml", "a loop of symbolic links"},
                                  std::pair{"folder.xml", "a folder, not a file"}}) {
    const std::string path = tmp.file(name);
    const Run r = run_guarded("check '" + path + "'");
    check_no_crash_no_hang(r);
    CHECK(r.exit_code == 2);
    CHECK(first_diagnostic(r) == path + ": error: cannot read chart file '" + path + "': " + why);
  }
}

TEST_CASE("bad input: a chart file over 256 MiB is refused before it is read", "[bad_input]") {
  TempDir tmp;
  // Sparse: 300 MiB that take no disk and, were they read, 300 MiB of memory and more to parse.
  const std::string path = tmp.file("huge.xml");
  { std::ofstream(path) << "<chart"; }
  std::filesystem::resize_file(path, 300ull << 20);
  const Run r = run_guarded("check '" + path + "'");
  check_no_crash_no_hang(r);
  CHECK(r.exit_code == 2);
  CHECK(first_diagnostic(r) ==
        path + ": error: chart file '" + path + "' is 300.0 MiB; a chart file may have up to 256 MiB");
}
