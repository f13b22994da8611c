#include "tests/support/chart_fixture.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "engine/loader.hpp"

extern char** environ;

namespace fbc::testing {

namespace fs = std::filesystem;

std::shared_ptr<const CompiledChart> must_compile(std::string_view xml, const CompileOptions& o) {
  Diagnostics d;
  auto c = compile_xml(xml, d, o);
  INFO(diag_text(d));
  REQUIRE(c);
  return c;
}

std::shared_ptr<const CompiledChart> compile_xml(std::string_view xml, Diagnostics& d, const CompileOptions& o,
                                                 const std::string& path) {
  const auto doc = load_chart_text(xml, path, d);
  if (!doc) return nullptr;
  return compile(*doc, o, d);
}

std::string diag_text(const Diagnostics& d) {
  std::string s;
  for (const auto& x : d.all()) s += x.str() + "\n";
  return s;
}

TempDir::TempDir() {
  static std::atomic<int> counter{0};
  path_ = fs::temp_directory_path() / ("fbchart-test-" + std::to_string(getpid()) + "-" + std::to_string(counter++));
  fs::remove_all(path_);
  fs::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(path_, ec);
}

std::string TempDir::write(const std::string& name, std::string_view content) const {
  const fs::path p = path_ / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << content;
  return p.string();
}

SmallDisk::SmallDisk(const std::filesystem::path& dir, const std::string& size) : dir_(dir.string()) {
  std::filesystem::create_directory(dir);
  mounted_ = geteuid() == 0 && mount("tmpfs", dir_.c_str(), "tmpfs", 0, ("size=" + size).c_str()) == 0;
}

SmallDisk::~SmallDisk() {
  if (mounted_) umount(dir_.c_str());
}

std::vector<std::string> split_at(const std::string& s, char sep) {
  std::vector<std::string> fields(1);
  for (const char c : s) {
    if (c == sep)
      fields.emplace_back();
    else
      fields.back() += c;
  }
  return fields;
}

std::string file_contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<ShippedChart> compilable_shipped_charts() {
  std::vector<ShippedChart> v;
  for (const auto& e : fs::recursive_directory_iterator(FBCHART_SOURCE_DIR "/charts")) {
    if (e.path().extension() != ".xml") continue;
    Diagnostics d;
    ShippedChart s{e.path().string(), load_chart_file(e.path().string(), d), nullptr, {}};
    if (!s.doc) continue;
    s.chart = compile(*s.doc, {}, d);
    if (!s.chart) continue;
    s.diagnostics = d.all();
    v.push_back(std::move(s));
  }
  std::sort(v.begin(), v.end(), [](const ShippedChart& a, const ShippedChart& b) { return a.path < b.path; });
  return v;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> v;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

std::vector<std::string> csv_lines(const std::string& text) {
  std::vector<std::string> v;
  for (auto& l : lines_of(text))
    if (!l.starts_with('#')) v.push_back(l);
  return v;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t k = text.find(what); k != std::string::npos; k = text.find(what, k + 1)) ++n;
  return n;
}

pid_t spawn_fbchart(const std::vector<std::string>& args, const std::string& err_file) {
  std::vector<std::string> all = {FBCHART_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  REQUIRE(posix_spawn(&pid, FBCHART_BINARY, &fa, nullptr, argv.data(), environ) == 0);
  posix_spawn_file_actions_destroy(&fa);
  return pid;
}

CliResult run_command(const std::string& command) {
  TempDir tmp;
  const std::string out = tmp.file("stdout"), err = tmp.file("stderr");
  const std::string cmd = "cd '" + source_dir() + "' && (" + command + ") >'" + out + "' 2>'" + err + "' </dev/null";
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = file_contents(out);
  r.err = file_contents(err);
  return r;
}

CliResult run_fbchart(const std::string& args, const std::string& env) {
  return run_command((env.empty() ? "" : "env " + env + " ") + "'" + std::string(FBCHART_BINARY) + "' " + args);
}

}  // namespace fbc::testing
