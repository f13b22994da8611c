// The distributed sweeps of docs/sweeps.md, run as written there: the GNU
// parallel block with Debian's parallel, and the Slurm array script once per
// task with the variables Slurm sets; each merge must give, byte for byte, the
// table of the same sweep run in one piece (issue 17).
#include <fmt/format.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "tests/support/chart_fixture.hpp"

using namespace fbc::testing;
namespace fs = std::filesystem;

namespace {

// The ```sh blocks of a Markdown file, in order.
std::vector<std::string> sh_blocks(const std::string& md) {
  std::vector<std::string> blocks;
  std::istringstream in(md);
  std::string line, block;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!inside && line == "```sh") {
      inside = true;
      block.clear();
    } else if (inside && line == "```") {
      inside = false;
      blocks.push_back(block);
    } else if (inside) {
      block += line + "\n";
    }
  }
  return blocks;
}

const std::string& block_with(const std::vector<std::string>& blocks, const std::string& what) {
  for (const auto& b : blocks)
    if (b.find(what) != std::string::npos) return b;
  FAIL("docs/sweeps.md has no ```sh block with " << what);
  return blocks.front();
}

// A folder to run the docs' commands in, as a user would from a checkout: charts/ is the source's,
// fbchart the one built, first on PATH.
struct Workdir {
  TempDir dir;
  Workdir() {
    fs::create_directory_symlink(source_dir() + "/charts", dir.file("charts"));
    fs::create_directory(dir.file("bin"));
    fs::create_symlink(FBCHART_BINARY, dir.file("bin/fbchart"));
  }
  CliResult run(const std::string& script, const std::string& env = "") const {
    std::ofstream(dir.file("script.sh"), std::ios::trunc) << script;
    return run_command("cd '" + dir.path().string() + "' && env " + env + " PATH='" + dir.file("bin") +
                       "':\"$PATH\" bash -e script.sh");
  }
};

}  // namespace

TEST_CASE("docs/sweeps.md: the GNU parallel and the Slurm array sweeps merge into the table of one run",
          "[sweep][cli][cluster]") {
  const auto blocks = sh_blocks(file_contents(source_dir() + "/docs/sweeps.md"));
  const std::string& parallel = block_with(blocks, "parallel -j");
  const std::string& slurm = block_with(blocks, "#SBATCH --array=");
  // The merge block after the script (the parallel block merges in its last line).
  const std::string* merge = nullptr;
  for (std::size_t k = 0; k + 1 < blocks.size(); ++k)
    if (&blocks[k] == &slurm) merge = &blocks[k + 1];
  REQUIRE(merge);
  REQUIRE_THAT(*merge, Catch::StartsWith("fbchart sweep-merge"));

  // The sweep in one piece: the parallel block's SWEEP, in one run.
  const std::string sweep_line = parallel.substr(0, parallel.find("\nparallel"));
  Workdir one;
  auto r = one.run(sweep_line + "\nfbchart sweep $SWEEP --out single\n");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string single = file_contents(one.dir.file("single/sweep.csv"));
  CHECK_THAT(single, Catch::Contains("\n# sweep vary: dyn.Jm_hat=0.006:0.018:0.002\n"));
  // The example measures something: its figure moves by more than half across the variants (the
  // emulation error with the inertia estimate off, against it right).
  double lo = 1e300, hi = 0;
  for (const auto& line : csv_lines(single))
    if (!line.empty() && std::isdigit(static_cast<unsigned char>(line[0]))) {
      const auto cells = split_at(line, ',');
      const double v = std::stod(cells[cells.size() - 2]);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  CHECK(hi > 1.5 * lo);

  Workdir gnu;
  r = gnu.run(parallel);
  INFO(r.out + r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(file_contents(gnu.dir.file("out/jm_h/sweep.csv")) == single);
  CHECK(file_contents(gnu.dir.file("out/jm_h/sweep.svg")) == file_contents(one.dir.file("single/sweep.svg")));
  CHECK(fs::exists(gnu.dir.file("out/jm_h/shard8/shard.txt")));

  // Slurm: the array's range from its #SBATCH line, each task's variables as Slurm sets them.
  std::smatch m;
  REQUIRE(std::regex_search(slurm, m, std::regex(R"(#SBATCH --array=(\d+)-(\d+))")));
  const int first = std::stoi(m[1]), last = std::stoi(m[2]);
  REQUIRE(std::regex_search(slurm, m, std::regex(R"(#SBATCH --cpus-per-task=(\d+))")));
  const std::string cpus = m[1];
  Workdir cluster;
  for (int task = first; task <= last; ++task) {
    const std::string env = fmt::format(
        "SLURM_JOB_NAME=fbchart-sweep SLURM_ARRAY_JOB_ID=4242 SLURM_JOB_ID={} SLURM_ARRAY_TASK_ID={} "
        "SLURM_ARRAY_TASK_MIN={} SLURM_ARRAY_TASK_MAX={} SLURM_ARRAY_TASK_COUNT={} SLURM_ARRAY_TASK_STEP=1 "
        "SLURM_CPUS_PER_TASK={} SLURM_SUBMIT_DIR='{}'",
        4242 + task, task, first, last, last - first + 1, cpus, cluster.dir.path().string());
    r = cluster.run(slurm, env);
    INFO("task " << task << ": " << r.err);
    REQUIRE(r.exit_code == 0);
  }
  r = cluster.run(*merge);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(file_contents(cluster.dir.file("out/slurm/sweep.csv")) == single);
}
