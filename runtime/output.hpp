// Writing results safely: never a truncated file that looks complete, never
// over the user's files without --force.
#pragma once

#include <string>
#include <vector>

namespace fbc {

// Creates `dir` if needed. Fails (with why) when it holds any of `files` and !force.
bool prepare_output_dir(const std::string& dir, const std::vector<std::string>& files, bool force, std::string* why);

// Writes to a temporary file beside `path`, then renames it into place.
bool write_file_atomic(const std::string& path, const std::string& content, std::string* why);

}  // namespace fbc
