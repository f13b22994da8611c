// The layout shows the architecture: includes only point downward, from the
// command line to the services and porting, to the writers, to the engine.
// A new include that points up or sideways fails here, naming the line.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <string>

namespace fs = std::filesystem;

namespace {

// Each room, and the rooms its files may include (besides their own).
const std::map<std::string, std::set<std::string>> kMayUse = {
    {"engine", {}},
    {"blocks", {"engine"}},
    {"runtime/io", {"engine"}},
    {"runtime/sim", {"runtime/io", "engine"}},
    {"runtime/port", {"runtime/io", "engine"}},
    {"runtime/fmi", {"runtime/io", "engine"}},
    {"runtime/cli", {"runtime/sim", "runtime/port", "runtime/fmi", "runtime/io", "engine"}},
};

// The room of a path relative to the source tree: its longest prefix in kMayUse.
std::string room_of(const std::string& rel) {
  std::string best;
  for (const auto& [room, uses] : kMayUse)
    if (rel.rfind(room + "/", 0) == 0 && room.size() > best.size()) best = room;
  return best;
}

}  // namespace

TEST_CASE("runtime/ and engine/ include only downward", "[layout]") {
  const fs::path root = FBCHART_SOURCE_DIR;
  const std::regex include(R"(^\s*#\s*include\s*"([^"]+)\")");
  std::size_t files = 0, arrows = 0;
  std::set<std::string> rooms_seen;
  for (const std::string top : {"engine", "blocks", "runtime"})
    for (const auto& e : fs::recursive_directory_iterator(root / top)) {
      const auto ext = e.path().extension();
      if (!e.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
      const std::string rel = fs::relative(e.path(), root).generic_string();
      const std::string room = room_of(rel);
      INFO(rel);
      REQUIRE_FALSE(room.empty());  // every source file lives in a room
      rooms_seen.insert(room);
      ++files;
      std::ifstream in(e.path());
      std::string line;
      for (int n = 1; std::getline(in, line); ++n) {
        std::smatch m;
        if (!std::regex_search(line, m, include)) continue;
        const std::string target = room_of(m[1].str());
        if (target.empty() || target == room) continue;
        ++arrows;
        INFO(rel << ":" << n << ": includes " << m[1].str() << " (" << target << ")");
        CHECK(kMayUse.at(room).count(target) == 1);
      }
    }
  CHECK(rooms_seen.size() == kMayUse.size());
  CHECK(files > 100);
  CHECK(arrows > 50);  // the scan saw the includes it checks
}

TEST_CASE("each room of runtime/ opens its main header with what it owns and may use", "[layout]") {
  const fs::path root = FBCHART_SOURCE_DIR;
  for (const auto& [header, room] :
       std::map<std::string, std::string>{{"runtime/cli/command.hpp", "runtime/cli"},
                                          {"runtime/sim/simulation.hpp", "runtime/sim"},
                                          {"runtime/io/output.hpp", "runtime/io"},
                                          {"runtime/port/port_model.hpp", "runtime/port"},
                                          {"runtime/fmi/fmu_export.hpp", "runtime/fmi"}}) {
    std::ifstream in(root / header);
    std::string first;
    std::getline(in, first);
    INFO(header);
    CHECK(first.rfind("// " + room + ": ", 0) == 0);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    CHECK(text.find("May use") != std::string::npos);
  }
  // runtime/ holds rooms only: no source file directly in it.
  for (const auto& e : fs::directory_iterator(root / "runtime")) CHECK(e.is_directory());
}

// CLI11's header costs seconds of compile time per file (runtime/cli/options.hpp says why); the
// commands declare their options through that facade.
TEST_CASE("only main.cpp and the options facade include CLI11", "[layout]") {
  const fs::path root = FBCHART_SOURCE_DIR;
  const std::regex include(R"(^\s*#\s*include\s*<CLI/)");
  std::set<std::string> including;
  for (const std::string top : {"engine", "blocks", "runtime"})
    for (const auto& e : fs::recursive_directory_iterator(root / top)) {
      if (!e.is_regular_file()) continue;
      std::ifstream in(e.path());
      for (std::string line; std::getline(in, line);)
        if (std::regex_search(line, include)) including.insert(fs::relative(e.path(), root).generic_string());
    }
  CHECK(including == std::set<std::string>{"runtime/cli/main.cpp", "runtime/cli/options.cpp"});
}
