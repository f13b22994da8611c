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

// The caps of the inputs the commands read whole: a trace or recording may be as large as a long
// run writes (it is read into memory all the same); a PLCopen project or a documentation page is
// text a person or a tool wrote.
inline constexpr std::uintmax_t kMaxTraceBytes = std::uintmax_t{16} << 30;
inline constexpr std::uintmax_t kMaxProjectBytes = std::uintmax_t{256} << 20;
inline constexpr std::uintmax_t kMaxPageBytes = std::uintmax_t{64} << 20;

}  // namespace fbc
