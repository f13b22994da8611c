// The docs as a walk (issue 33): every page's shell blocks, run in order as a user types them, in a
// fresh folder holding only a copy of the shipped charts, with fbchart on PATH. Each command exits
// 0, or the code its line says (`# exit code 3: ...`); a command that collides with an earlier one's
// output folder fails the walk, as it would fail the user.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "tests/support/chart_fixture.hpp"

using namespace fbc::testing;
namespace fs = std::filesystem;

namespace {

// The ```sh blocks of a Markdown page, each as its lines, continuations ("\" at the end) joined.
std::vector<std::vector<std::string>> walk_blocks(const std::string& page) {
  std::vector<std::vector<std::string>> blocks;
  std::istringstream in(page);
  bool inside = false;
  std::string pending;
  for (std::string line; std::getline(in, line);) {
    if (!inside && line == "```sh") {
      inside = true;
      blocks.emplace_back();
      continue;
    }
    if (inside && line.rfind("```", 0) == 0) {
      inside = false;
      continue;
    }
    if (!inside) continue;
    if (!line.empty() && line.back() == '\\') {
      pending += line.substr(0, line.size() - 1) + " ";
      continue;
    }
    blocks.back().push_back(pending + line);
    pending.clear();
  }
  return blocks;
}

// A shell line without its trailing comment (a '#' after a blank, outside quotes).
std::string uncommented(const std::string& line) {
  char quote = 0;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '#' && k > 0 && line[k - 1] == ' ') {
      std::string s = line.substr(0, k);
      while (!s.empty() && s.back() == ' ') s.pop_back();
      return s;
    }
  }
  return line;
}

// One page's blocks as a bash script: each command checked for its exit code, the first that
// differs named with what it printed. Build and install lines (make ...) and job scripts for a
// batch system (a block that starts with #!) are not the walk's: the tests build fbchart, and
// tests/cli/test_sweep_cluster.cpp runs the Slurm script as Slurm would (and the merge after it,
// marked "# on the cluster").
std::string walk_script(const std::vector<std::vector<std::string>>& blocks, int* commands) {
  std::string script = "set -u\n";
  const std::regex expected(R"(#\s*exit code (\d+))");
  for (const auto& block : blocks) {
    if (!block.empty() && block.front().rfind("#!", 0) == 0) continue;
    for (const std::string& full : block) {
      const std::size_t lead = full.find_first_not_of(' ');
      if (lead == std::string::npos || full[lead] == '#' || full.compare(lead, 5, "make ") == 0) continue;
      if (full.find("# on the cluster") != std::string::npos) continue;  // after a batch job the walk does not run
      std::smatch m;
      const int code = std::regex_search(full, m, expected) ? std::stoi(m[1]) : 0;
      const std::string line = uncommented(full);
      if (line.find('=') != std::string::npos && line.find(' ') > line.find('=')) {  // NAME="..." for later lines
        script += line + "\n";
        continue;
      }
      ++*commands;
      script += fmt::format("( {} ) >walk.out 2>&1; rc=$?\n"
                            "if [ $rc -ne {} ]; then echo 'walk: exit '$rc' (not {}) from: {}'; tail -5 walk.out; "
                            "exit 1; fi\n",
                            line, code, code, std::regex_replace(line, std::regex("'"), "'\\''"));
    }
  }
  return script;
}

}  // namespace

TEST_CASE("docs as a walk: every page's commands run in order in a fresh folder, none collides",
          "[cli][docs][issue33]") {
  std::vector<std::string> pages{source_dir() + "/README.md"};
  for (const auto& e : fs::directory_iterator(source_dir() + "/docs"))
    if (e.path().extension() == ".md") pages.push_back(e.path().string());
  std::sort(pages.begin() + 1, pages.end());
  const std::string bin = fs::path(FBCHART_BINARY).parent_path().string();
  int total = 0;
  for (const auto& page : pages) {
    const auto blocks = walk_blocks(file_contents(page));
    int commands = 0;
    const std::string script = walk_script(blocks, &commands);
    if (commands == 0) continue;
    DYNAMIC_SECTION(fs::path(page).filename().string()) {
      TempDir dir;
      fs::copy(source_dir() + "/charts", dir.file("charts"), fs::copy_options::recursive);
      std::ofstream(dir.file("walk.sh")) << script;
      const auto r = run_command(fmt::format("cd {} && PATH={}:\"$PATH\" bash walk.sh", quoted(dir.path().string()),
                                             quoted(bin)));
      INFO(page << ": " << commands << " command(s)\n" << r.out << r.err);
      CHECK(r.exit_code == 0);
      // Nothing was written beside the charts: outputs go to out/ (or where a command says).
      for (const auto& e : fs::recursive_directory_iterator(dir.file("charts")))
        CHECK(fs::exists(source_dir() / fs::relative(e.path(), dir.path())));
    }
    total += commands;
  }
  CHECK(total > 30);
}
