// fbchart verify: is each output set in a folder whole, and of one run? Checks
// every file its manifest lists (runtime/io/manifest.hpp) against its SHA-256.
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "runtime/cli/command.hpp"
#include "runtime/io/manifest.hpp"

namespace fbc {

namespace {

namespace fs = std::filesystem;

struct VerifyArgs {
  std::vector<std::string> dirs;
};

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

int verify(const VerifyArgs& a, std::ostream& out, std::ostream& err) {
  int rc = kExitOk;
  for (const auto& dir : a.dirs) {
    struct stat st {};
    if (lstat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode)) {
      err << fmt::format("error: '{}' is not a folder{}; name an output folder (--out of run, sweep, twin, ...)\n", dir,
                         S_ISLNK(st.st_mode) ? " but a symbolic link" : "");
      rc = kExitInvalid;
      continue;
    }
    std::error_code ec;
    const std::vector<std::string> manifests = manifests_in(dir, ec);
    if (ec) {
      err << fmt::format("error: cannot read folder '{}': {}\n", dir, ec.message());
      rc = kExitFailure;
      continue;
    }
    if (manifests.empty()) {
      err << fmt::format("error: '{}' holds no manifest (*.manifest): no whole output set is there; a run may be "
                         "publishing into it now (try again), or its files were written by an fbchart older than "
                         "manifests\n",
                         dir);
      rc = std::max(rc, kExitFailure);
      continue;
    }
    for (const auto& m : manifests) {
      std::vector<std::string> names;
      const auto problems = check_manifest(m, &names);
      if (problems.empty()) {
        out << fmt::format("ok: {}: {} file(s), one whole set: {}\n", m, names.size(), joined(names));
        continue;
      }
      for (const auto& p : problems) err << "error: " << p << '\n';
      err << fmt::format("{}: not a whole set ({} problem(s)); a run may be publishing into the folder now (try "
                         "again), or its files were changed since\n",
                         m, problems.size());
      rc = std::max(rc, kExitFailure);
    }
  }
  return rc;
}

const CommandRegistration reg{
    {"verify", "check that each output set in a folder is whole and of one run, against its manifest", 28,
     [](Options& cmd) {
       auto a = std::make_shared<VerifyArgs>();
       cmd.add_option("dirs", a->dirs, "output folders (--out of run, twin, sweep, linearize, compare)").required();
       return [a] { return verify(*a, std::cout, std::cerr); };
     }}};

}  // namespace
}  // namespace fbc
