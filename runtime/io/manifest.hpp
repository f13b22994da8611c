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
#include <system_error>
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

// A manifest as read once, by a reader that checks the files it reads against
// it: read the manifest once, then check every file against what it held then.
struct ManifestRead {
  std::string path;                   // the manifest
  std::vector<ManifestEntry> entries;
  std::string error;                  // set: the file is no manifest (why); entries empty
  const ManifestEntry* find(std::string_view name) const;
};

// A manifest read now: its entries, or why it is not one.
ManifestRead read_manifest(const std::string& path);

// The *.manifest entries of `dir` that are not links, sorted; ec set where the folder cannot be read.
std::vector<std::string> manifests_in(const std::string& dir, std::error_code& ec);

// The manifest beside `path` that lists that file, read now; else one beside
// it that cannot be read as a manifest (its error set); else nullopt (no set
// speaks for the file: written before manifests, or being published now).
std::optional<ManifestRead> manifest_for(const std::string& path);

// Whether `content`, as read from `path`, is the file `m` lists: empty when it
// is, else what is wrong (another run publishing there, or the file changed).
std::string mismatch(const ManifestRead& m, const std::string& path, std::string_view content);

// manifest_for and mismatch at once, for a reader of one file: empty where no manifest lists it.
std::string set_mismatch(const std::string& path, std::string_view content);
}  // namespace fbc
