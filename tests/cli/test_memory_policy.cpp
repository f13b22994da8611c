// fbchart runs itself again with glibc's transparent huge pages for malloc
// (runtime/cli/memory_policy.hpp): a large chart then takes far fewer page faults,
// and GLIBC_TUNABLES set by the user is left alone.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <fstream>
#include <string>
#include <vector>

#include "bench/synthetic.hpp"
#include "tests/support/chart_fixture.hpp"

extern char** environ;

using namespace fbc::testing;

namespace {
// Under AddressSanitizer the test below has nothing to run.
#if !defined(__SANITIZE_ADDRESS__)

struct Child {
  int exit_code = -1;
  long minor_faults = 0;
};

// `fbchart check path` with GLIBC_TUNABLES removed from the environment, or set to `tunables`.
Child check_with(const std::string& path, const char* tunables) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (std::string(*e).rfind("GLIBC_TUNABLES=", 0) != 0) env.emplace_back(*e);
  if (tunables) env.push_back(std::string("GLIBC_TUNABLES=") + tunables);
  std::vector<char*> envp;
  for (auto& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::string exe = FBCHART_BINARY, cmd = "check", file = path;
  char* argv[] = {exe.data(), cmd.data(), file.data(), nullptr};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  Child c;
  if (posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv, envp.data()) == 0) {
    int status = 0;
    rusage ru{};
    if (wait4(pid, &status, 0, &ru) == pid && WIFEXITED(status)) c = {WEXITSTATUS(status), ru.ru_minflt};
  }
  posix_spawn_file_actions_destroy(&fa);
  return c;
}

bool huge_pages_available() {
  std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string mode;
  std::getline(f, mode);
  return mode.find("[always]") != std::string::npos || mode.find("[madvise]") != std::string::npos;
}

#endif
}  // namespace

TEST_CASE("memory: fbchart asks glibc for huge pages unless GLIBC_TUNABLES is set", "[memory][cli]") {
#if defined(__SANITIZE_ADDRESS__)
  SUCCEED("built with AddressSanitizer: its allocator reads no glibc tunables, fbchart does not run itself again");
#else
  TempDir dir;
  const std::string chart = dir.write("big.xml", fbc::bench::synthetic_xml(30'000));  // a 3 MB file, ~35 MB of memory
  const Child own = check_with(chart, nullptr);
  const Child users = check_with(chart, "glibc.malloc.hugetlb=0");
  REQUIRE(own.exit_code == 0);
  REQUIRE(users.exit_code == 0);
  INFO("page faults: " << own.minor_faults << " with fbchart's choice, " << users.minor_faults << " without");
  if (huge_pages_available()) CHECK(own.minor_faults * 3 < users.minor_faults);
  else WARN("transparent huge pages are off on this machine: nothing to compare");
  CHECK(users.minor_faults > 2000);  // 4 KiB pages: some 8 MiB at least, for a chart of 30 000 blocks
#endif
}
