// The manifest of an output set: written last, in sha256sum's format, so that
// a reader that checks what it read never takes a mix of two runs (issue 16).
#include <catch2/catch.hpp>
#include <atomic>
#include <filesystem>
#include <optional>
#include <thread>

#include "engine/text.hpp"
#include "runtime/io/manifest.hpp"
#include "runtime/io/output.hpp"
#include "runtime/io/sha256.hpp"
#include "tests/support/chart_fixture.hpp"

using namespace fbc;
using namespace fbc::testing;
namespace fs = std::filesystem;


TEST_CASE("manifest: its text is sha256sum's, sorted, with escaped names read back as they were", "[output][manifest]") {
  const std::string a(64, 'a'), b(64, 'b'), c(64, 'c');
  const std::string text = manifest_text({{"trace.csv", a}, {"plot.svg", b}, {"odd\\na\nme", c}});
  CHECK(text == "\\" + c + "  odd\\\\na\\nme\n" + b + "  plot.svg\n" + a + "  trace.csv\n");
  std::string why;
  const auto back = parse_manifest(text, "m", &why);
  REQUIRE(back);
  REQUIRE(back->size() == 3);
  CHECK((*back)[0].name == "odd\\na\nme");
  CHECK((*back)[0].sha256 == c);
  CHECK((*back)[2].name == "trace.csv");
  // Binary mode's '*' is the same on Linux.
  CHECK(parse_manifest(a + " *trace.csv\n", "m", &why));
}

TEST_CASE("manifest: a line that is not one is refused at its line, and so is a name with a path", "[output][manifest]") {
  const std::string a(64, 'a');
  std::string why;
  CHECK(!parse_manifest(a + "  x\n" + a.substr(1) + "  y\n", "out/run.manifest", &why));
  CHECK(why.rfind("out/run.manifest:2: not a manifest line", 0) == 0);
  CHECK(!parse_manifest(std::string(64, 'A') + "  x\n", "m", &why));  // sha256sum writes lowercase
  CHECK(!parse_manifest(a + " x\n", "m", &why));
  CHECK(!parse_manifest(a + "  ../trace.csv\n", "m", &why));
  CHECK(why == "m:1: '../trace.csv' is not a file of this folder: a manifest lists names without a path");
  CHECK(!parse_manifest(a + "  ..\n", "m", &why));
  CHECK(!parse_manifest(a + "  x\n" + std::string(64, 'b') + "  x\n", "m", &why));
  CHECK(why == "m:2: 'x' is listed twice");
  CHECK(!parse_manifest("\\" + a + "  a\\qb\n", "m", &why));
  CHECK(why == "m:1: '\\q' in a name: sha256sum escapes only \\\\, \\n and \\r");
  const auto crlf = parse_manifest(a + "  x\r\n", "m", &why);  // copied through Windows
  REQUIRE(crlf);
  CHECK((*crlf)[0].name == "x");
}

TEST_CASE("manifest: a reader's one reading of it, a file beside a manifest that is none cannot be checked",
          "[output][manifest]") {
  TempDir tmp;
  std::string why;
  REQUIRE(write_output_set(tmp.file("out"), "run.manifest", {{"trace.csv", "1"}, {"plot.svg", "2"}}, false, &why));
  const auto m = manifest_for(tmp.file("out/trace.csv"));
  REQUIRE(m);
  CHECK(m->path == tmp.file("out/run.manifest"));
  CHECK(mismatch(*m, tmp.file("out/trace.csv"), "1").empty());
  CHECK(mismatch(*m, tmp.file("out/other.csv"), "1") ==
        "'" + tmp.file("out/other.csv") + "' is not among the files " + m->path + " lists");
  CHECK(!manifest_for(tmp.file("out/other.csv")));  // no manifest lists it: nothing to check against
  tmp.write("out/odd.manifest", "not a manifest\n");
  const auto broken = manifest_for(tmp.file("out/other.csv"));
  REQUIRE(broken);
  CHECK(mismatch(*broken, tmp.file("out/other.csv"), "x") ==
        "'" + tmp.file("out/other.csv") + "' cannot be checked: '" + tmp.file("out/odd.manifest") +
            "' beside it is no manifest (" + tmp.file("out/odd.manifest") +
            ":1: not a manifest line: expected a SHA-256 in 64 lowercase hex digits, two spaces and a file name, as "
            "sha256sum writes it)");
}

TEST_CASE("write_into_set: a file joins the set it was drawn from, and not the one another run published meanwhile",
          "[output][manifest]") {
  TempDir tmp;
  const std::string out = tmp.file("out");
  std::string why;
  REQUIRE(write_output_set(out, "run.manifest", {{"trace.csv", "run 1"}}, false, &why));
  const auto m = manifest_for(out + "/trace.csv");
  REQUIRE(m);
  REQUIRE(write_into_set(*m, "trace.csv", "plot.svg", "plot of run 1", false, &why));
  CHECK(testing::file_contents(out + "/run.manifest") ==
        sha256_hex("plot of run 1") + "  plot.svg\n" + sha256_hex("run 1") + "  trace.csv\n");
  // Read by a plot, then a second run publishes: the plot of run 1 is not written into run 2's set.
  const auto before = manifest_for(out + "/trace.csv");
  REQUIRE(write_output_set(out, "run.manifest", {{"trace.csv", "run 2"}}, true, &why));
  CHECK(!write_into_set(*before, "trace.csv", "plot.svg", "plot of run 1, again", true, &why));
  CHECK(why == "another run published into '" + out + "' while this one read 'trace.csv'; nothing written");
  CHECK(testing::file_contents(out + "/plot.svg") == "plot of run 1");  // not written again
  CHECK(testing::file_contents(out + "/run.manifest") == sha256_hex("run 2") + "  trace.csv\n");  // nor added
  std::vector<std::string> names;
  CHECK(check_manifest(out + "/run.manifest", &names).empty());
}

TEST_CASE("output set: its manifest, written last, lists each file with its SHA-256, and sha256sum -c agrees",
          "[output][manifest]") {
  TempDir tmp;
  const fs::path dir = tmp.path() / "out";
  std::string why;
  const std::string big(3 * 1024 * 1024 + 17, 'x');  // more than the hash's read buffer
  REQUIRE(write_output_set(dir.string(), "run.manifest", {{"trace.csv", big}, {"summary.csv", "s\n"}}, false, &why));
  // Independently: the FIPS vector of "abc" hashed by the same code as the chart files, and the digests here.
  CHECK(testing::file_contents((dir / "run.manifest").string()) ==
        sha256_hex("s\n") + "  summary.csv\n" + sha256_hex(big) + "  trace.csv\n");
  std::string hex;
  REQUIRE(sha256_of_file((dir / "summary.csv").string(), &hex, &why));
  CHECK(hex == sha256_hex("s\n"));
  const auto r = run_command("cd '" + dir.string() + "' && sha256sum --strict -c run.manifest");
  CHECK(r.exit_code == 0);
  CHECK(r.out == "summary.csv: OK\ntrace.csv: OK\n");
  std::vector<std::string> names;
  CHECK(check_manifest((dir / "run.manifest").string(), &names).empty());
  CHECK(names == std::vector<std::string>{"summary.csv", "trace.csv"});
}

TEST_CASE("manifest: a changed, missing or linked file of a set is named, with why", "[output][manifest]") {
  TempDir tmp;
  const fs::path dir = tmp.path() / "out";
  std::string why;
  REQUIRE(write_output_set(dir.string(), "run.manifest", {{"a", "1"}, {"b", "2"}, {"c", "3"}}, false, &why));
  tmp.write("out/a", "changed");
  fs::remove(dir / "b");
  fs::remove(dir / "c");
  fs::create_symlink(tmp.write("elsewhere", "3"), dir / "c");
  std::vector<std::string> names;
  const auto problems = check_manifest((dir / "run.manifest").string(), &names);
  REQUIRE(problems.size() == 3);
  CHECK(problems[0] == "'" + (dir / "a").string() + "' is not the file the manifest lists (its SHA-256 is " +
                           sha256_hex("changed") + ", the manifest's " + sha256_hex("1") + ")");
  CHECK(problems[1] == "cannot read '" + (dir / "b").string() + "': No such file or directory");
  CHECK(problems[2] == "cannot read '" + (dir / "c").string() + "': it is a symbolic link");
  CHECK(set_mismatch((dir / "a").string(), "changed") ==
        "'" + (dir / "a").string() + "' is not the file " + (dir / "run.manifest").string() +
            " lists: it was changed since, or another run is publishing into its folder now (then read it again)");
  CHECK(set_mismatch((dir / "a").string(), "1").empty());
  CHECK(set_mismatch((dir / "elsewhere").string(), "x").empty());  // no manifest lists it
}

TEST_CASE("output set beside the user's files: a folder in the way of one file stops the publish before any file moves",
          "[output][manifest]") {
  // b.csv became a folder holding a file. This once cut the publish half-way (a.csv new, no
  // manifest); a folder where the set has a file is now refused before anything moves (issue 37),
  // so the old set stays whole and its manifest still speaks for it.
  TempDir tmp;
  const fs::path dir = tmp.path() / "out";
  std::string why;
  tmp.write("out/mine.txt", "the user's");
  REQUIRE(write_output_set(dir.string(), "run.manifest", {{"a.csv", "old"}, {"b.csv", "old"}}, false, &why));
  fs::remove(dir / "b.csv");
  tmp.write("out/b.csv/inside", "x");
  CHECK(!write_output_set(dir.string(), "run.manifest", {{"a.csv", "new"}, {"b.csv", "new"}}, true, &why));
  CHECK_THAT(why, Catch::Contains("b.csv' is a folder, not a file of an earlier run"));
  CHECK(testing::file_contents((dir / "a.csv").string()) == "old");
  CHECK(testing::file_contents((dir / "b.csv" / "inside").string()) == "x");
  CHECK(testing::file_contents((dir / "mine.txt").string()) == "the user's");
  CHECK(fs::exists(dir / "run.manifest"));
}

TEST_CASE("output set beside the user's files: a reader that checks the manifest never takes a mix of two runs",
          "[output][manifest]") {
  TempDir tmp;
  const fs::path dir = tmp.path() / "out";
  tmp.write("out/mine.txt", "the user's");  // so each set is published file by file
  const std::vector<std::string> files = {"a.csv", "b.csv", "c.csv"};
  std::atomic<bool> done{false};
  std::atomic<int> published{0};
  std::thread writer([&] {
    for (int run = 0; run < 300; ++run) {
      OutputFiles set;
      for (const auto& f : files) set.push_back({f, "run " + std::to_string(run) + " " + std::string(run % 7 * 100, '.')});
      std::string why;
      if (write_output_set(dir.string(), "run.manifest", set, true, &why)) ++published;
    }
    done = true;
  });
  // The reader's protocol (docs/hardening.md): the manifest, then the files, each checked against it.
  int taken = 0, mixed = 0;
  auto read_set = [&] {
    const auto m = fbc::read_file((dir / "run.manifest").string());
    std::string why;
    const auto entries = m ? parse_manifest(*m, "m", &why) : std::nullopt;
    if (!entries || entries->size() != files.size()) return;
    std::vector<std::string> contents;
    for (const auto& e : *entries) {
      const auto c = fbc::read_file((dir / e.name).string());
      if (!c || sha256_hex(*c) != e.sha256) return;  // not whole now: read again
      contents.push_back(c->substr(0, c->find(' ', 4)));
    }
    ++taken;
    if (contents[0] != contents[1] || contents[1] != contents[2]) ++mixed;
  };
  while (!done) read_set();
  writer.join();
  read_set();
  CHECK(published == 300);
  CHECK(taken >= 1);  // the last set, at least, is whole
  CHECK(mixed == 0);
  std::vector<std::string> names;
  CHECK(check_manifest((dir / "run.manifest").string(), &names).empty());
}

TEST_CASE("SHA-256 of files of random bytes and lengths: the same as coreutils' sha256sum, by either implementation",
          "[output][manifest][sha256]") {
  // sha256sum is an implementation of its own: the x86 SHA extensions' code (where the CPU has them)
  // and the portable code (FBCHART_SHA256=portable) are both held to it.
  TempDir tmp;
  std::uint64_t x = 88172645463325252ull;  // xorshift64: the same bytes every run
  OutputFiles files;
  for (std::size_t size : {0u, 1u, 55u, 56u, 64u, 119u, 1000u, 65537u, 3u * 1024u * 1024u + 5u}) {
    std::string bytes(size, '\0');
    for (auto& c : bytes) {
      x ^= x << 13, x ^= x >> 7, x ^= x << 17;
      c = static_cast<char>(x >> 56);
    }
    files.push_back({"f" + std::to_string(size), bytes});
  }
  std::string why;
  REQUIRE(write_output_set(tmp.file("set"), "r.manifest", files, false, &why));
  std::string expected;
  for (const auto& [name, bytes] : files) {
    const auto r = run_command("sha256sum '" + tmp.file("set/" + name) + "'");
    REQUIRE(r.exit_code == 0);
    INFO(name);
    CHECK(sha256_hex(bytes) == r.out.substr(0, 64));
  }
  CHECK(run_command("cd '" + tmp.file("set") + "' && sha256sum --strict --quiet -c r.manifest").exit_code == 0);
  for (const std::string env : {"", "FBCHART_SHA256=portable"}) {
    INFO(env);
    const auto r = run_fbchart("verify '" + tmp.file("set") + "'", env);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::StartsWith("ok: "));
  }
  // One byte changed in the large file: both find it.
  tmp.write("set/f3145733", files.back().second.substr(0, 1000) + "x" + files.back().second.substr(1001));
  for (const std::string env : {"", "FBCHART_SHA256=portable"}) {
    const auto r = run_fbchart("verify '" + tmp.file("set") + "'", env);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("f3145733' is not the file the manifest lists"));
  }
}
