#include "runtime/io/input_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <system_error>

#include "engine/text.hpp"

namespace fbc {

std::optional<std::string> read_input_file(const std::string& path, std::uintmax_t max_bytes, const char* what,
                                           std::string* why) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    *why = std::filesystem::exists(path, ec) ? fmt::format("'{}' is not a regular file", path)
                                             : fmt::format("cannot read '{}': no such file", path);
    return std::nullopt;
  }
  if (std::filesystem::file_size(path, ec) > max_bytes) {
    *why = fmt::format("'{}' is over {} bytes: not a {}", path, max_bytes, what);
    return std::nullopt;
  }
  auto text = read_file(path);
  if (!text) *why = fmt::format("cannot read '{}'", path);
  return text;
}

}  // namespace fbc
