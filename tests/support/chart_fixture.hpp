// Helpers for chart-level tests: compile XML from a string, files in a
// temporary folder, and the fbchart binary run as a user would run it.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/compiler.hpp"
#include "engine/context.hpp"
#include "engine/diagnostics.hpp"

namespace fbc::testing {

// Compiles `xml` as if read from file `path`; diagnostics go to `d`.
std::shared_ptr<const CompiledChart> compile_xml(std::string_view xml, Diagnostics& d, const CompileOptions& o = {},
                                                 const std::string& path = "test.xml");

// All diagnostics as text, one per line, for failure messages and matching.
std::string diag_text(const Diagnostics& d);

// Compiles xml, or fails the test with the diagnostics.
std::shared_ptr<const CompiledChart> must_compile(std::string_view xml, const CompileOptions& o = {});

// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, std::string_view content) const;  // returns the path

 private:
  std::filesystem::path path_;
};

// A tmpfs of `size` ("64m") mounted on the new folder `dir`, unmounted when this goes: a small disk
// for the full-disk cases. Only root can mount one; elsewhere mounted() is false.
class SmallDisk {
 public:
  SmallDisk(const std::filesystem::path& dir, const std::string& size);
  ~SmallDisk();
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  bool mounted() const { return mounted_; }

 private:
  std::string dir_;
  bool mounted_ = false;
};

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

// Runs the fbchart binary with `args` (a shell-quoted string) in the source folder.
// env: "NAME=value ..." set for that run only.
CliResult run_fbchart(const std::string& args, const std::string& env = "");
// `path` in single quotes, for the shell string run_fbchart takes.
inline std::string quoted(const std::string& path) { return "'" + path + "'"; }

// Runs a shell command in the source folder.
CliResult run_command(const std::string& command);

// Starts the fbchart binary with `args` and returns at once (its stdout to /dev/null, its stderr
// to `err_file`): for tests that stop it while it runs. waitpid is the caller's.
pid_t spawn_fbchart(const std::vector<std::string>& args, const std::string& err_file);

// The whole file; throws std::runtime_error when it cannot be read.
std::string file_contents(const std::string& path);

// The fields of `s` between each `sep`; empty ones are kept, so "a,,b," gives four.
std::vector<std::string> split_at(const std::string& s, char sep);

// The lines of a text, without their '\n'.
std::vector<std::string> lines_of(const std::string& text);
// The lines of a CSV output that are not its '#' lines (provenance, a sweep's identity).
std::vector<std::string> csv_lines(const std::string& text);

// How often `what` occurs in `text` (overlapping occurrences counted).
std::size_t count_of(const std::string& text, const std::string& what);

// A shipped chart file (charts/**/*.xml) that compiles on its own, with the compiler's diagnostics
// (its warnings, for lint).
struct ShippedChart {
  std::string path;
  std::shared_ptr<const ChartDoc> doc;
  std::shared_ptr<const CompiledChart> chart;
  std::vector<Diagnostic> diagnostics;
};
// All of them, by path; sub-charts with inputs left open are not charts of their own and are left out.
std::vector<ShippedChart> compilable_shipped_charts();

// A chart of one block: the integral of rate = 2 rad/s, output w; one group at 1 ms on a 250 µs base clock.
inline constexpr const char* kRampChart = R"(<chart name="small" baseClock="250us">
  <runtimeGroups><group number="1" sampling="1ms"/></runtimeGroups>
  <parameters><param name="rate" value="2" unit="rad/s"/></parameters>
  <interface><output name="w" unit="rad/s" from="ramp.Y"/></interface>
  <blocks>
    <block type="INT" name="ramp"><pin name="X" param="rate"/><pin name="TI" value="1s"/></block>
  </blocks>
</chart>
)";

inline std::string source_dir() { return FBCHART_SOURCE_DIR; }

}  // namespace fbc::testing
