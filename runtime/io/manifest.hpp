// The manifest of a published output set: the last file a command publishes,
// listing every file of the set with its SHA-256, in the format of `sha256sum`
// (so `sha256sum -c run.manifest` checks a set by hand). While a set is being
// replaced file by file there is no manifest, and a file that differs from the
// one its manifest lists is of another run: a reader that checks what it read
// against the manifest never takes a mix of two runs (docs/hardening.md).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fbc {

struct ManifestEntry {
  std::string name;    // a file in the manifest's folder
  std::string sha256;  // 64 lowercase hex digits
};

// The manifest's text: a line per entry, sorted by name; a name holding '\' or
// a newline is escaped as sha256sum escapes it.
std::string manifest_text(std::vector<ManifestEntry> entries);

// The entries of a manifest's text; nullopt with why ("shown:line: ...") where a line is not one.
std::optional<std::vector<ManifestEntry>> parse_manifest(std::string_view text, const std::string& shown,
                                                         std::string* why);

// Checks the set that `manifest_path` lists against the files beside it. Empty
// when every file is there, not a link, with its hash; else one line per file
// that is not, saying why. `names`: the files listed, for the caller's report.
std::vector<std::string> check_manifest(const std::string& manifest_path, std::vector<std::string>* names);

// Where a manifest beside `path` lists that file and `content` (what was read
// from it) is not what it lists: the warning to give (another run is
// publishing there, or the file was changed since). Empty otherwise.
std::string set_mismatch(const std::string& path, std::string_view content);

// The manifest beside `path` that lists it: its path, or empty where none does.
std::string manifest_listing(const std::string& path);

// Adds `name` to the manifest at `manifest_path`, or gives it its new hash:
// for a file a command writes into a set it belongs to (plot.svg redrawn from
// the set's trace.csv). The manifest is replaced whole.
bool update_manifest(const std::string& manifest_path, const std::string& name, std::string_view content,
                     std::string* why);

}  // namespace fbc
