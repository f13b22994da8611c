#include "runtime/cli/emit.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <ostream>

#include "runtime/cli/command.hpp"
#include "runtime/io/output.hpp"

namespace fbc::port {

int emit(const std::string& path, const std::string& text, bool force, const std::string& done, std::ostream& out,
         std::ostream& err) {
  if (path.empty() || path == "-") {
    out << text;
    return kExitOk;
  }
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !force) {
    err << fmt::format("error: '{}' already exists; pass --force to overwrite it\n", path);
    return kExitFailure;
  }
  std::string why;
  if (!write_file_atomic(path, text, &why, force)) {
    err << "error: " << why << '\n';
    return kExitFailure;
  }
  err << done << '\n';
  return kExitOk;
}

}  // namespace fbc::port
