// Reading a file the user names as input (a parameter file, a table of variants): only a regular
// file, and only up to a size, so that a FIFO, a device or /dev/zero gives an error, not a hang.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace fbc {

// The bytes of `path`, which must be a regular file of at most max_bytes; else nullopt, and why
// ("'x' is not a regular file", "cannot read 'x': no such file", "'x' is over N bytes: not a
// <what>"). Throws nothing.
std::optional<std::string> read_input_file(const std::string& path, std::uintmax_t max_bytes, const char* what,
                                           std::string* why);

}  // namespace fbc
