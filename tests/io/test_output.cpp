// Output sets: all or none, no mix of two runs, nothing through a link, no
// temporary left by a failure or a stop (issue 16).
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <thread>

#include "runtime/io/output.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;
namespace fs = std::filesystem;

namespace {

// Every name in `dir`, sorted ("" for a folder that is not there).
std::string listing(const fs::path& dir) {
  std::vector<std::string> v;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  std::string s;
  for (const auto& n : v) s += n + " ";
  return s;
}


// The "# set: ..." line a file of a run carries: which run wrote it.
std::string set_line(const std::string& path) {
  const std::string t = file_contents(path);
  const auto at = t.find("rate=");
  return at == std::string::npos ? "" : t.substr(at, t.find('\n', at) - at);
}

// Waits until `parent` holds a staging folder of a set named `name` (the run is past its checks).
bool wait_for_staging(const fs::path& parent, const std::string& name, pid_t pid) {
  for (int k = 0; k < 3000; ++k) {
    for (const auto& e : fs::directory_iterator(parent))
      if (e.path().filename().string().rfind("." + name + ".fbchart-", 0) == 0) return true;
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;  // ended before: the test cannot stop it
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

TEST_CASE("output set: published whole into a new folder, nothing left beside it", "[output]") {
  TempDir tmp;
  const fs::path dir = tmp.path() / "out";
  std::string why;
  {
    auto set = OutputSet::open(dir.string(), {"m.manifest", {"a.csv", "b.svg"}}, false, &why);
    REQUIRE(set);
    CHECK(set->add("a.csv", "1\n", &why));
    CHECK(!fs::exists(dir));  // nothing visible before publish
    CHECK(set->add("b.svg", "<svg/>", &why));
    REQUIRE(set->publish(&why));
  }
  CHECK(listing(dir) == "a.csv b.svg m.manifest ");
  CHECK(listing(tmp.path()) == "out ");  // no staging folder left
  CHECK(file_contents((dir / "a.csv").string()) == "1\n");
  CHECK((fs::status(dir).permissions() & fs::perms::others_read) != fs::perms::none);  // not mkdtemp's 0700
}

TEST_CASE("output set: a set never published leaves nothing, not even its folder", "[output]") {
  TempDir tmp;
  const fs::path dir = tmp.path() / "new" / "out";
  std::string why;
  {
    auto set = OutputSet::open(dir.string(), {"m.manifest", {"a.csv"}}, false, &why);
    REQUIRE(set);
    CHECK(set->add("a.csv", "half", &why));
  }  // a failed run: destroyed unpublished
  CHECK(!fs::exists(dir));
  CHECK(listing(tmp.path() / "new").empty());
}

TEST_CASE("output set: --force replaces the family whole, without it a file of the family is refused", "[output]") {
  TempDir tmp;
  const fs::path dir = tmp.path() / "out";
  std::string why;
  REQUIRE(write_output_set(dir.string(), "run.manifest", {{"trace.csv", "old"}, {"plot.svg", "old plot"}}, false, &why));
  CHECK(!OutputSet::open(dir.string(), {"run.manifest", {"trace.csv", "plot.svg"}}, false, &why));
  CHECK(why == "'" + (dir / "trace.csv").string() + "' already exists; pass --force to overwrite it, or choose another --out");
  auto set = OutputSet::open(dir.string(), {"run.manifest", {"trace.csv", "plot.svg"}}, true, &why);
  REQUIRE(set);
  CHECK(set->add("trace.csv", "new", &why));
  REQUIRE(set->publish(&why));
  // The old plot is of the old run: it does not stay beside the new trace.
  CHECK(listing(dir) == "run.manifest trace.csv ");
  CHECK(file_contents((dir / "trace.csv").string()) == "new");
  CHECK(listing(tmp.path()) == "out ");
}

TEST_CASE("output set: the user's own files in the folder are kept", "[output]") {
  TempDir tmp;
  const fs::path dir = tmp.path() / "out";
  fs::create_directories(dir / "notes");
  tmp.write("out/readme.txt", "mine");
  tmp.write("out/trace.csv", "old");
  tmp.write("out/plot.svg", "old plot");
  std::string why;
  auto set = OutputSet::open(dir.string(), {"run.manifest", {"trace.csv", "plot.svg"}}, true, &why);
  REQUIRE(set);
  CHECK(set->add("trace.csv", "new", &why));
  REQUIRE(set->publish(&why));
  CHECK(listing(dir) == "notes readme.txt run.manifest trace.csv ");
  CHECK(file_contents((dir / "readme.txt").string()) == "mine");
  CHECK(file_contents((dir / "trace.csv").string()) == "new");
}

TEST_CASE("output set: an empty --out is refused, not taken for the current folder", "[output][issue37]") {
  std::string why;
  CHECK(!OutputSet::open("", {"run.manifest", {"trace.csv"}}, true, &why));
  CHECK(why == "the output folder is empty (--out ''): name a folder, or '.' for the current one");
  const auto r = run_fbchart("run " + quoted(source_dir() + "/charts/deml/deml.xml") + " --duration 5ms -o ''");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("the output folder is empty (--out '')"));
}

TEST_CASE("output set: a folder where the set has a file is the user's, with --force too: refused, kept whole",
          "[output][issue37]") {
  // Issue 37: out/trace.csv/ holding the user's files was swapped out with the old set and removed.
  TempDir tmp;
  const fs::path dir = tmp.path() / "out";
  tmp.write("out/trace.csv/data.txt", "precious");
  const std::string expected = "'" + (dir / "trace.csv").string() +
                               "' is a folder, not a file of an earlier run: fbchart replaces only the files it writes, "
                               "never a folder or what is in it; move it, or choose another --out";
  for (const bool force : {false, true}) {
    std::string why;
    CHECK(!OutputSet::open(dir.string(), {"run.manifest", {"trace.csv", "plot.svg"}}, force, &why));
    CHECK(why == expected);
  }
  // One that appears while a run runs is refused at publishing, and nothing is published.
  fs::remove_all(dir / "trace.csv");
  std::string why;
  auto set = OutputSet::open(dir.string(), {"run.manifest", {"trace.csv", "plot.svg"}}, true, &why);
  REQUIRE(set);
  CHECK(set->add("plot.svg", "new plot", &why));
  tmp.write("out/trace.csv/data.txt", "precious");
  CHECK_FALSE(set->publish(&why));
  CHECK(why == expected + "; nothing of this run was published");
  set.reset();
  CHECK(file_contents((dir / "trace.csv" / "data.txt").string()) == "precious");
  CHECK(listing(dir) == "trace.csv ");
  // fbchart run --force, end to end: exit 1, the folder and its file as they were.
  const auto r = run_fbchart("run " + quoted(source_dir() + "/charts/deml/deml.xml") + " --duration 5ms --force -o " +
                             quoted(dir.string()));
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("is a folder, not a file of an earlier run"));
  CHECK(file_contents((dir / "trace.csv" / "data.txt").string()) == "precious");
}

TEST_CASE("output set: two sets into one folder: without --force the second is refused, with it the last wins whole",
          "[output]") {
  TempDir tmp;
  const fs::path dir = tmp.path() / "out";
  std::string why;
  for (const bool force : {false, true}) {
    fs::remove_all(dir);
    auto a = OutputSet::open(dir.string(), {"m.manifest", {"x", "y"}}, force, &why);
    auto b = OutputSet::open(dir.string(), {"m.manifest", {"x", "y"}}, force, &why);  // both opened before either publishes
    REQUIRE(a);
    REQUIRE(b);
    CHECK(a->add("x", "a", &why));
    CHECK(a->add("y", "a", &why));
    CHECK(b->add("x", "b", &why));
    REQUIRE(a->publish(&why));
    CHECK(b->publish(&why) == force);
    if (!force) CHECK(why.find("appeared while this run ran") != std::string::npos);
    b.reset();
    CHECK(listing(dir) == (force ? "m.manifest x " : "m.manifest x y "));
    CHECK(file_contents((dir / "x").string()) == (force ? "b" : "a"));
    CHECK(listing(tmp.path()) == "out ");
  }
}

TEST_CASE("output set: links are never written through", "[output]") {
  TempDir tmp;
  const fs::path dir = tmp.path() / "out";
  fs::create_directories(dir);
  const std::string victim = tmp.write("victim", "precious");
  fs::create_symlink(victim, dir / "trace.csv");
  std::string why;
  // A link under a result's name counts as that result: refused without --force.
  CHECK(!OutputSet::open(dir.string(), {"run.manifest", {"trace.csv"}}, false, &why));
  REQUIRE(write_output_set(dir.string(), "run.manifest", {{"trace.csv", "new"}}, true, &why));
  CHECK(file_contents(victim) == "precious");
  CHECK(!fs::is_symlink(dir / "trace.csv"));
  CHECK(file_contents((dir / "trace.csv").string()) == "new");

  // The output folder itself a link: refused, with what to do.
  fs::create_directory_symlink(dir, tmp.path() / "link");
  CHECK(!OutputSet::open((tmp.path() / "link").string(), {"run.manifest", {"trace.csv"}}, true, &why));
  CHECK(why.find("is a symbolic link; fbchart does not write through links") != std::string::npos);

  // One file: a link at its place is replaced, not followed.
  fs::create_symlink(victim, tmp.path() / "plot.svg");
  CHECK(!write_file_atomic((tmp.path() / "plot.svg").string(), "svg", &why, false));
  REQUIRE(write_file_atomic((tmp.path() / "plot.svg").string(), "svg", &why, true));
  CHECK(file_contents(victim) == "precious");
  CHECK(file_contents((tmp.path() / "plot.svg").string()) == "svg");
  CHECK(listing(tmp.path()) == "link out plot.svg victim ");
}

TEST_CASE("fbchart run: two runs at once into one --out: never both without --force, never a mix with it",
          "[output][cli]") {
  TempDir tmp;
  const std::string chart = tmp.write("ramp.xml", kRampChart);
  const std::string out = tmp.file("out");
  for (const bool force : {false, true}) {
    fs::remove_all(out);
    const std::string f = force ? " --force" : "";
    // Each writes trace.csv and plot.svg; one sets rate=3, the other rate=5.
    const std::string cmd = "'" + std::string(FBCHART_BINARY) + "' run '" + chart + "' --duration 20s --plot --out '" +
                            out + "'" + f + " --set rate=";
    const auto r = run_command("(" + cmd + "3 >/dev/null 2>&1; echo a=$? >" + tmp.file("a") + ") & (" + cmd +
                               "5 >/dev/null 2>&1; echo b=$? >" + tmp.file("b") + ") & wait");
    REQUIRE(r.exit_code == 0);
    const std::string codes = file_contents(tmp.file("a")) + file_contents(tmp.file("b"));
    CAPTURE(codes);
    if (force)
      CHECK(codes == "a=0\nb=0\n");
    else
      CHECK((codes == "a=0\nb=1\n" || codes == "a=1\nb=0\n"));
    CHECK(listing(out) == "plot.svg run.manifest trace.csv ");
    const std::string s = set_line(out + "/trace.csv");
    CHECK((s == "rate=3" || s == "rate=5"));
    CHECK(set_line(out + "/plot.svg") == s);  // one run's set
    CHECK(listing(tmp.path()).find(".out.fbchart-") == std::string::npos);
  }
}

TEST_CASE("fbchart run: SIGTERM, SIGINT and SIGHUP stop it cleanly: nothing published, no temporary left",
          "[output][cli]") {
  TempDir tmp;
  const std::string chart = tmp.write("ramp.xml", kRampChart);
  const fs::path out = tmp.path() / "out";
  REQUIRE(run_fbchart("run '" + chart + "' --duration 1s --out '" + out.string() + "'").exit_code == 0);
  const std::string before = file_contents((out / "trace.csv").string());
  for (const int sig : {SIGTERM, SIGINT, SIGHUP}) {
    CAPTURE(sig);
    // Long enough (4e8 ticks) that it is still running when stopped; a sparse trace keeps its memory small.
    const pid_t pid = spawn_fbchart({"run", chart, "--duration", "100000s", "--sample", "100s", "--out",
                                     out.string(), "--force"},
                                    tmp.file("err"));
    REQUIRE(wait_for_staging(tmp.path(), "out", pid));
    REQUIRE(kill(pid, sig) == 0);
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    CHECK(WIFSIGNALED(status));
    CHECK(WTERMSIG(status) == sig);
    CHECK(file_contents(tmp.file("err")).find("; nothing of this run was published, its temporary files are removed\n") !=
          std::string::npos);
    CHECK(file_contents((out / "trace.csv").string()) == before);  // the previous set, whole
    CHECK(listing(tmp.path()) == "err out ramp.xml ");
  }
}

TEST_CASE("fbchart run: a stop the caller ignores (nohup) stays ignored", "[output][cli]") {
  TempDir tmp;
  const std::string chart = tmp.write("ramp.xml", kRampChart);
  const fs::path out = tmp.path() / "out";
  // The child inherits SIGHUP ignored, as under nohup.
  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  sigaction(SIGHUP, &ignore, &old);
  const pid_t pid = spawn_fbchart({"run", chart, "--duration", "100000s", "--sample", "100s", "--out", out.string()},
                                  tmp.file("err"));
  sigaction(SIGHUP, &old, nullptr);
  REQUIRE(wait_for_staging(tmp.path(), "out", pid));
  REQUIRE(kill(pid, SIGHUP) == 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  int status = 0;
  CHECK(waitpid(pid, &status, WNOHANG) == 0);  // still running
  REQUIRE(kill(pid, SIGTERM) == 0);
  REQUIRE(waitpid(pid, &status, 0) == pid);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);
  CHECK(listing(tmp.path()) == "err ramp.xml ");
}

TEST_CASE("fbchart run: a full disk: refused before the run, or failing it, and nothing published", "[output][cli]") {
  TempDir tmp;
  const fs::path disk = tmp.path() / "disk";
  const SmallDisk small(disk, "64m");
  if (!small.mounted()) {
    WARN("a small tmpfs cannot be mounted here (needs root): the full-disk cases are not run");
    return;
  }
  const std::string chart = tmp.write("ramp.xml", kRampChart);
  const std::string out = (disk / "out").string();

  // 4e6 rows (at the group's 1 ms) of about 24 bytes: more than the 64 MB there are, said before the run.
  auto r = run_fbchart("run '" + chart + "' --duration 4000s --sample 1ms --out '" + out + "'");
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("error: the trace would take about 0.1 GB on disk (4000000 rows x 1 signal(s)); the file system of '" +
                   out + "' has 0.1 GB free") != std::string::npos);
  CHECK(listing(disk).empty());

  // It fits when the run starts; then the disk fills up while it runs (its CSV rows, or a trace.mat's columns).
  for (const std::string format : {"csv", "mat"}) {
    CAPTURE(format);
    const pid_t pid = spawn_fbchart(
        {"run", chart, "--duration", "20000s", "--sample", "1s", "--format", format, "--out", out}, tmp.file("err"));
    REQUIRE(wait_for_staging(disk, "out", pid));
    {
      const int fd = open((disk / "filler").c_str(), O_WRONLY | O_CREAT, 0600);
      REQUIRE(fd >= 0);
      std::vector<char> block(1 << 20, 'x');
      while (write(fd, block.data(), block.size()) > 0) {
      }
      for (std::size_t n = 4096; n > 0; n /= 2)
        while (write(fd, block.data(), n) > 0) {
        }
      close(fd);
    }
    int status = 0;
    REQUIRE(waitpid(pid, &status, 0) == pid);
    CHECK(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    CHECK(file_contents(tmp.file("err")).find("cannot write '" + out + "/trace." + format + "': No space left on device") !=
          std::string::npos);
    CHECK(listing(disk) == "filler ");
    fs::remove(disk / "filler");
  }
}
