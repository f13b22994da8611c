// fbchart sweep as a batch job: its identity in every table, rows kept as
// variants finish, --resume after a stop, sweep-merge refusing another
// sweep's shards, progress without a terminal, --quiet, a screenful of table (issue 17).
#include <signal.h>
#include <fmt/format.h>
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "runtime/cli/progress.hpp"
#include "runtime/sim/sweep.hpp"
#include "runtime/io/sha256.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;
namespace fs = std::filesystem;

namespace {

// The '#' lines of a table (its identity).
std::vector<std::string> head_of(const std::string& text) {
  std::vector<std::string> v;
  for (auto& l : lines_of(text))
    if (l.starts_with('#')) v.push_back(l);
  return v;
}

// Six variants of a ramp, each 12 million ticks: long enough to stop the sweep between two of them.
std::vector<std::string> sweep_args(const std::string& chart, const std::string& out, const char* jobs = "1") {
  return {"sweep", chart, "--vary", "rate=1:6:1", "--duration", "3000s", "--metric", "final:w", "--jobs", jobs,
          "--out", out};
}
std::string shell_words(const std::vector<std::string>& args) {
  std::string s;
  for (const auto& a : args) s += " '" + a + "'";
  return s;
}

}  // namespace

TEST_CASE("sweep: a stop keeps the finished rows in variant order, --resume ends byte-identical to an "
          "uninterrupted sweep",
          "[sweep][cli][resume]") {
  TempDir dir;
  const std::string chart = dir.write("ramp.xml", kRampChart);
  const auto full = run_fbchart(shell_words(sweep_args(chart, dir.file("full"))) + " --quiet");
  INFO(full.err);
  REQUIRE(full.exit_code == 0);
  const std::string full_csv = file_contents(dir.file("full/sweep.csv"));
  REQUIRE(csv_lines(full_csv).size() == 7);  // the header, six variants

  // Stopped by SIGTERM (a Slurm time limit) once two variants are finished.
  const fs::path cut = dir.file("cut"), partial = cut / "sweep.partial.csv";
  const pid_t pid = spawn_fbchart(sweep_args(chart, cut.string()), dir.file("err"));
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < until &&
         (!fs::exists(partial) || csv_lines(file_contents(partial.string())).size() < 3))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  REQUIRE(kill(pid, SIGTERM) == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGTERM);
  CHECK_THAT(file_contents(dir.file("err")),
             Catch::Contains("stopped by SIGTERM; the variants finished are kept in " + partial.string() +
                             "; the same command with --resume continues the sweep"));
  CHECK_FALSE(fs::exists(cut / "sweep.csv"));
  const std::string kept = file_contents(partial.string());
  const auto kept_rows = csv_lines(kept), full_rows = csv_lines(full_csv);
  REQUIRE(kept_rows.size() >= 3);
  REQUIRE(kept_rows.size() < full_rows.size());  // stopped in the middle
  for (std::size_t k = 0; k < kept_rows.size(); ++k) CHECK(kept_rows[k] == full_rows[k]);  // a prefix, in order
  // Its head: the sweep's identity (the finished table's '#' lines), and a line saying it is unfinished.
  auto kept_head = head_of(kept);
  REQUIRE(kept_head.size() == head_of(full_csv).size() + 1);
  CHECK_THAT(kept_head.back(), Catch::StartsWith("# partial: "));
  kept_head.pop_back();
  CHECK(kept_head == head_of(full_csv));
  for (const auto& e : fs::directory_iterator(dir.path())) CHECK_FALSE(e.path().filename().string().starts_with(".cut"));

  // Without --resume the journal is not overwritten.
  auto r = run_fbchart(shell_words(sweep_args(chart, cut.string())));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("holds an interrupted sweep; pass --resume to continue it, or --force"));
  CHECK(file_contents(partial.string()) == kept);

  // SIGKILL in a write leaves part of a line: --resume cuts it off and runs that variant again.
  std::ofstream(partial, std::ios::app) << std::to_string(kept_rows.size() - 1) << ",4,1";
  r = run_fbchart(shell_words(sweep_args(chart, cut.string(), "2")) + " --resume");  // another job count: the same rows
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains(fmt::format("({} of them finished before, in {})", kept_rows.size() - 1,
                                                partial.string())));
  CHECK(file_contents((cut / "sweep.csv").string()) == full_csv);
  CHECK(file_contents((cut / "sweep.svg").string()) == file_contents(dir.file("full/sweep.svg")));
  CHECK_FALSE(fs::exists(partial));
  r = run_fbchart(shell_words(sweep_args(chart, cut.string())) + " --resume");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no interrupted sweep in '" + cut.string() + "' (no sweep.partial.csv); its "
                                    "sweep.csv is a finished one"));
}

TEST_CASE("sweep --resume continues only the same sweep: another duration, --set or chart file is named",
          "[sweep][cli][resume]") {
  TempDir dir;
  const std::string chart = dir.write("ramp.xml", kRampChart);
  const std::string args = " --vary rate=1,2,3 --duration 20ms --metric final:w";
  auto r = run_fbchart("sweep '" + chart + "'" + args + " -q --out '" + dir.file("full") + "'");
  REQUIRE(r.exit_code == 0);
  const std::string full = file_contents(dir.file("full/sweep.csv"));
  // A journal as a stop after the second variant leaves it.
  const auto journal = [&] {
    std::string j;
    for (const auto& l : head_of(full)) j += l + "\n";
    j += "# partial: rows so far\n";
    for (std::size_t k = 0; k < 3; ++k) j += csv_lines(full)[k] + "\n";  // the header, variants 0 and 1
    fs::create_directories(dir.file("cut"));
    std::ofstream(dir.file("cut/sweep.partial.csv"), std::ios::trunc) << j;
  };
  const auto resume = [&](const std::string& other) {
    return run_fbchart("sweep '" + chart + "'" + other + " --resume --out '" + dir.file("cut") + "'");
  };
  journal();
  r = resume(" --vary rate=1,2,3 --duration 30ms --metric final:w");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("is of another sweep: 'sweep duration: 20 ms' in " + dir.file("cut") +
                                    "/sweep.partial.csv, 'sweep duration: 30 ms' in this sweep"));
  r = resume(args + " --set rate=2");
  CHECK(r.exit_code == 2);  // rate is both set and varied: refused before anything else
  r = resume(" --vary rate=1,2,4 --duration 20ms --metric final:w");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("'sweep vary: rate=1,2,3' in"));
  CHECK_THAT(r.err, Catch::Contains("'sweep vary: rate=1,2,4' in this sweep"));
  // The chart file changed since: its hash is named.
  std::string edited = kRampChart;
  edited.replace(edited.find("<blocks>"), 8, "<!-- edited --><blocks>");
  dir.write("ramp.xml", edited);
  r = resume(args);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("is of another sweep: 'chart: " + chart + " sha256:"));
  dir.write("ramp.xml", kRampChart);
  // A row that is not the variant it stands for (the file was edited).
  std::string j = file_contents(dir.file("cut/sweep.partial.csv"));
  j.replace(j.rfind("\n1,"), 3, "\n2,");
  std::ofstream(dir.file("cut/sweep.partial.csv"), std::ios::trunc) << j;
  r = resume(args);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("row 2 is not variant 1 of this sweep's"));
  // The same sweep: it goes on from there.
  journal();
  r = resume(args);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(file_contents(dir.file("cut/sweep.csv")) == full);
}

TEST_CASE("sweep: every table starts with the sweep's identity, sweep-merge refuses shards of another sweep, naming "
          "the difference",
          "[sweep][cli]") {
  TempDir dir;
  const std::string chart = dir.write("ramp.xml", kRampChart);
  const std::string args = "sweep '" + chart + "' --vary rate=1,2,3,4 --metric final:w -q";
  auto r = run_fbchart(args + " --duration 10ms --out '" + dir.file("single") + "'");
  REQUIRE(r.exit_code == 0);
  const auto head = head_of(file_contents(dir.file("single/sweep.csv")));
  // The provenance lines trace.csv has, then the arguments that shape the sweep.
  r = run_fbchart("run '" + chart + "' --duration 10ms --out '" + dir.file("run") + "'");
  REQUIRE(r.exit_code == 0);
  const auto trace_head = head_of(file_contents(dir.file("run/trace.csv")));
  REQUIRE(head.size() >= 4);
  CHECK(head[0] == trace_head[0]);  // # fbchart VERSION
  CHECK(head[1] == trace_head[1]);  // # chart: PATH sha256:...
  CHECK_THAT(head[1], Catch::StartsWith("# chart: " + chart + " sha256:"));
  CHECK(std::find(head.begin(), head.end(), "# sweep vary: rate=1,2,3,4") != head.end());
  CHECK(std::find(head.begin(), head.end(), "# sweep duration: 10 ms") != head.end());
  CHECK(std::find(head.begin(), head.end(), "# sweep figures: final(w)") != head.end());
  CHECK_THAT(file_contents(dir.file("single/sweep.svg")), Catch::Contains("# sweep vary: rate=1,2,3,4"));

  r = run_fbchart(args + " --duration 10ms --shard 1/2 --out '" + dir.file("s1") + "'");
  REQUIRE(r.exit_code == 0);
  CHECK(head_of(file_contents(dir.file("s1/sweep.csv"))).back() == "# shard: 1/2 of 4 variants");
  r = run_fbchart(args + " --duration 20ms --shard 2/2 --out '" + dir.file("s2") + "'");
  REQUIRE(r.exit_code == 0);
  r = run_fbchart("sweep-merge '" + dir.file("s1") + "' '" + dir.file("s2") + "' --out '" + dir.file("m") + "'");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("shard 2/2 is of another sweep than " + dir.file("s1") +
                                    ": 'sweep duration: 20 ms' in " + dir.file("s2") + ", 'sweep duration: 10 ms' in " +
                                    dir.file("s1")));
  CHECK_FALSE(fs::exists(dir.file("m")));
  r = run_fbchart(args + " --duration 10ms --set rate=5 --shard 2/2 --out '" + dir.file("s2") + "' --force");
  CHECK(r.exit_code == 2);  // rate is varied: it cannot be set too
  r = run_fbchart(args + " --duration 10ms --dataflow --shard 2/2 --out '" + dir.file("s2") + "' --force");
  REQUIRE(r.exit_code == 0);
  r = run_fbchart("sweep-merge '" + dir.file("s1") + "' '" + dir.file("s2") + "' --out '" + dir.file("m") + "'");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("'sweep options: --dataflow' in " + dir.file("s2") + ", nothing in"));
  // A table of one sweep beside the shard.txt of another is not taken.
  r = run_fbchart(args + " --duration 10ms --shard 2/2 --out '" + dir.file("s2") + "' --force");
  REQUIRE(r.exit_code == 0);
  const std::string good_meta = file_contents(dir.file("s2/shard.txt"));
  std::string meta = good_meta;
  meta[meta.find("identity sha256:") + 16] ^= 1;
  std::ofstream(dir.file("s2/shard.txt"), std::ios::trunc) << meta;
  r = run_fbchart("sweep-merge '" + dir.file("s1") + "' '" + dir.file("s2") + "' --out '" + dir.file("m") + "'");
  CHECK(r.exit_code == 2);  // the manifest tells first: shard.txt is not the file it lists
  CHECK_THAT(r.err, Catch::Contains("s2/shard.txt' is not the file " + dir.file("s2/sweep.manifest") + " lists"));
  // With the manifest made to list that shard.txt, the identities themselves disagree.
  std::string manifest = file_contents(dir.file("s2/sweep.manifest"));
  const std::size_t line = manifest.find(fbc::sha256_hex(good_meta) + "  shard.txt");
  REQUIRE(line != std::string::npos);
  manifest.replace(line, 64, fbc::sha256_hex(meta));
  std::ofstream(dir.file("s2/sweep.manifest"), std::ios::trunc) << manifest;
  r = run_fbchart("sweep-merge '" + dir.file("s1") + "' '" + dir.file("s2") + "' --out '" + dir.file("m") + "'");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("sweep.csv: its identity is not the one"));
  manifest.replace(line, 64, fbc::sha256_hex(good_meta));
  std::ofstream(dir.file("s2/sweep.manifest"), std::ios::trunc) << manifest;
  std::ofstream(dir.file("s2/shard.txt"), std::ios::trunc) << good_meta;
  r = run_fbchart("sweep-merge '" + dir.file("s1") + "' '" + dir.file("s2") + "' --out '" + dir.file("m") + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(file_contents(dir.file("m/sweep.csv")) == file_contents(dir.file("single/sweep.csv")));
  CHECK(file_contents(dir.file("m/sweep.svg")) == file_contents(dir.file("single/sweep.svg")));
}

TEST_CASE("sweep: without a terminal a progress line every --progress seconds, --quiet says only the result",
          "[sweep][cli][progress]") {
  TempDir dir;
  const std::string chart = dir.write("ramp.xml", kRampChart);
  const std::string args = "sweep '" + chart + "' --vary rate=1:6:1 --duration 3000s --metric final:w --jobs 1";
  auto r = run_fbchart(args + " --progress 0.05 --out '" + dir.file("a") + "'");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  std::size_t lines = 0;
  for (const auto& l : lines_of(r.err))
    if (l.starts_with("progress: ")) {
      ++lines;
      CHECK_THAT(l, Catch::Matches(R"(progress: [0-6]/6 variants, .* so far, (about .* left|time left not known yet))"));
    }
  CHECK(lines >= 1);
  CHECK(csv_lines(r.out).size() == 8);  // the header, six rows, the result line

  r = run_fbchart(args + " --quiet --progress 0.05 --out '" + dir.file("b") + "'");
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.empty());
  CHECK(lines_of(r.out).size() == 1);
  CHECK_THAT(r.out, Catch::StartsWith("swept chart 'small': 6 variant(s)"));
  CHECK(file_contents(dir.file("b/sweep.csv")) == file_contents(dir.file("a/sweep.csv")));
}

TEST_CASE("sweep: the table is printed up to a screenful, with the path of the rest", "[sweep][cli]") {
  TempDir dir;
  const std::string chart = dir.write("ramp.xml", kRampChart);
  const auto r = run_fbchart("sweep '" + chart + "' --vary rate=1:40:1 --duration 2ms --metric final:w --out '" +
                                 dir.file("s") + "'",
                             "LINES=20");
  REQUIRE(r.exit_code == 0);
  const auto out = lines_of(r.out);
  REQUIRE(out.size() == 18);  // 20 lines less the prompt and the command: header, 15 rows, the rest, the result
  CHECK_THAT(out[0], Catch::StartsWith("variant"));
  CHECK_THAT(out[15], Catch::StartsWith("     14"));
  CHECK(out[16] == "... 25 more row(s), all 40 in " + dir.file("s") + "/sweep.csv");
  CHECK(csv_lines(file_contents(dir.file("s/sweep.csv"))).size() == 41);
}

TEST_CASE("progress: the time left from the pace of this run's items", "[progress]") {
  CHECK(progress_text(3, 10, 0, 6.0, "variants") == "3/10 variants, 6.0 s so far, about 14 s left");
  // 2 were done before: 2 items in 4 s, 6 to go.
  CHECK(progress_text(4, 10, 2, 4.0, "variants") == "4/10 variants, 4.0 s so far, about 12 s left");
  CHECK(progress_text(2, 10, 2, 1.0, "variants") == "2/10 variants, 1.0 s so far, time left not known yet");
  CHECK(progress_text(10, 10, 0, 75.0, "variants") == "10/10 variants, 1 min 15 s so far");
  CHECK(format_wall_time(0.44) == "0.4 s");
  CHECK(format_wall_time(200) == "3 min 20 s");
  CHECK(format_wall_time(7300) == "2 h 01 min");
}

TEST_CASE("sweep: a second sweep into the folder of one that runs is refused, even with --force or --resume",
          "[sweep][cli][resume]") {
  TempDir dir;
  const std::string chart = dir.write("ramp.xml", kRampChart);
  const fs::path out = dir.file("out"), partial = out / "sweep.partial.csv";
  auto slow = sweep_args(chart, out.string());
  slow[5] = "300000s";  // each variant some seconds: still running when the others try
  const pid_t pid = spawn_fbchart(slow, dir.file("err"));
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < until && !fs::exists(partial))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const std::string before = file_contents(partial.string());
  for (const char* how : {" --force", " --resume"}) {
    const auto r = run_fbchart(shell_words(slow) + how);
    INFO(how << ": " << r.err);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("'" + partial.string() + "' is being written by another command now"));
  }
  CHECK(file_contents(partial.string()).starts_with(before));  // the running sweep's journal, untouched
  REQUIRE(kill(pid, SIGTERM) == 0);
  int status = 0;
  REQUIRE(waitpid(pid, &status, 0) == pid);
  CHECK(WIFSIGNALED(status));  // it was still running: the refusals were not a finished sweep's folder
}
