// cmake --install: an installed fbchart runs --native with the source and
// build trees it came from gone (hidden by a mount namespace), and finds its
// shipped charts and docs under the prefix (issue 17).
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>

#include "tests/support/chart_fixture.hpp"

using namespace fbc::testing;
namespace fs = std::filesystem;

namespace {

// `command` in a mount namespace of its own where the source and the build tree are empty
// folders: what a machine with only the installed fbchart sees. Needs root (CI runs as root).
CliResult without_trees(const std::string& command) {
  std::string hide = "mount -t tmpfs none '" + source_dir() + "'";
  const fs::path build = fs::weakly_canonical(FBCHART_BUILD_DIR), source = fs::weakly_canonical(source_dir());
  if (build.string().rfind(source.string() + "/", 0) != 0) hide += " && mount -t tmpfs none '" + build.string() + "'";
  return run_command("unshare --mount --propagation private sh -c \"" + hide + " && cd / && " + command + "\"");
}

}  // namespace

TEST_CASE("cmake --install: the installed fbchart builds native code with its source and build trees gone",
          "[cli][install][native]") {
  if (geteuid() != 0 || run_command("unshare --mount --propagation private true").exit_code != 0) {
    WARN("not run: hiding the trees needs a mount namespace (root); CI runs as root");
    return;
  }
  TempDir dir;
  const std::string prefix = dir.file("prefix");
  auto r = run_command(std::string("'") + FBCHART_CMAKE + "' --install '" + FBCHART_BUILD_DIR + "' --prefix '" +
                       prefix + "'");
  INFO(r.out + r.err);
  REQUIRE(r.exit_code == 0);
  for (const char* f : {"bin/fbchart", "share/fbchart/include/engine/native_frame.hpp",
                        "share/fbchart/include/blocks/add.hpp", "share/fbchart/include/fbchart_native.hpp.gch",
                        "share/fbchart/charts/experiments/fig13.xml",
                        "share/doc/fbchart/README.md", "share/doc/fbchart/sweeps.md"})
    CHECK(fs::exists(fs::path(prefix) / f));

  const std::string chart = dir.write("ramp.xml", kRampChart);
  r = run_fbchart("run '" + chart + "' --duration 50ms --out '" + dir.file("interp") + "'");
  REQUIRE(r.exit_code == 0);
  r = without_trees("test ! -e '" + source_dir() + "/engine' && FBCHART_NATIVE_CACHE=off '" + prefix +
                    "/bin/fbchart' run '" + chart + "' --native --duration 50ms --out '" + dir.file("native") +
                    "' && '" + prefix + "/bin/fbchart' check '" + prefix + "/share/fbchart/charts/experiments/fig13.xml'");
  INFO(r.out + r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("native code: 1 block(s) compiled in"));
  CHECK_THAT(r.out, Catch::Contains("with the precompiled headers"));  // the installed ones: the trees are gone
  // A header changed after they were precompiled: they are not the headers there, so they are parsed.
  const fs::path header = fs::path(prefix) / "share/fbchart/include/blocks/int.hpp";
  fs::last_write_time(header, fs::last_write_time(fs::path(prefix) / "share/fbchart/include/fbchart_native.hpp.gch") +
                                  std::chrono::seconds(5));
  r = without_trees("FBCHART_NATIVE_CACHE=off '" + prefix + "/bin/fbchart' run '" + chart + "' --native --duration 50ms "
                    "--out '" + dir.file("native2") + "'");
  INFO(r.out + r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("native code: 1 block(s) compiled in"));
  CHECK_THAT(r.out, !Catch::Contains("precompiled"));
  CHECK(csv_lines(file_contents(dir.file("native2/trace.csv"))) == csv_lines(file_contents(dir.file("interp/trace.csv"))));
  CHECK(csv_lines(file_contents(dir.file("native/trace.csv"))) == csv_lines(file_contents(dir.file("interp/trace.csv"))));

  // The binary alone, without the prefix's headers, cannot: the headers are what the install adds.
  fs::create_directory(dir.file("lone"));
  fs::copy_file(prefix + "/bin/fbchart", dir.file("lone/fbchart"));
  r = without_trees("FBCHART_NATIVE_CACHE=off '" + dir.file("lone/fbchart") + "' run '" + chart +
                    "' --native --duration 50ms --out '" + dir.file("lone_out") + "'");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("native_frame.hpp"));
}
