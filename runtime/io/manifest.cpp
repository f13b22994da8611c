#include "runtime/io/manifest.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <filesystem>

#include <fmt/format.h>

#include "engine/text.hpp"
#include "runtime/io/sha256.hpp"

namespace fbc {

namespace fs = std::filesystem;

namespace {

bool is_hex_digest(std::string_view s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

// A manifest's file names are plain names in its own folder: no path, no '.' or '..'.
bool is_plain_name(std::string_view n) {
  return !n.empty() && n != "." && n != ".." && n.find('/') == std::string_view::npos &&
         n.find('\0') == std::string_view::npos;
}

}  // namespace

std::string manifest_text(std::vector<ManifestEntry> entries) {
  std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  std::string out;
  for (const auto& e : entries) {
    // sha256sum's escape: a line that starts with '\' has "\\" for '\' and "\n" for a newline in its name.
    const bool escape = e.name.find_first_of("\\\n\r") != std::string::npos;
    std::string name;
    for (char c : e.name) name += c == '\\' ? "\\\\" : c == '\n' ? "\\n" : c == '\r' ? "\\r" : std::string(1, c);
    out += fmt::format("{}{}  {}\n", escape ? "\\" : "", e.sha256, name);
  }
  return out;
}

std::optional<std::vector<ManifestEntry>> parse_manifest(std::string_view text, const std::string& shown,
                                                         std::string* why) {
  std::vector<ManifestEntry> entries;
  std::size_t line_no = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    std::string_view line = text.substr(at, end - at);
    at = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);  // a manifest copied through Windows
    const bool escaped = !line.empty() && line[0] == '\\';
    if (escaped) line.remove_prefix(1);
    // "<digest>  <name>" (text mode) or "<digest> *<name>" (binary mode): the same on Linux.
    if (line.size() < 67 || !is_hex_digest(line.substr(0, 64)) || line[64] != ' ' ||
        (line[65] != ' ' && line[65] != '*')) {
      *why = fmt::format("{}:{}: not a manifest line: expected a SHA-256 in 64 lowercase hex digits, two spaces "
                         "and a file name, as sha256sum writes it",
                         shown, line_no);
      return std::nullopt;
    }
    ManifestEntry e{std::string(line.substr(66)), std::string(line.substr(0, 64))};
    if (escaped) {
      std::string name;
      for (std::size_t k = 0; k < e.name.size(); ++k) {
        if (e.name[k] != '\\' || k + 1 == e.name.size()) {
          name += e.name[k];
          continue;
        }
        const char c = e.name[++k];
        if (c != 'n' && c != 'r' && c != '\\') {
          *why = fmt::format("{}:{}: '\\{}' in a name: sha256sum escapes only \\\\, \\n and \\r", shown, line_no, c);
          return std::nullopt;
        }
        name += c == 'n' ? '\n' : c == 'r' ? '\r' : c;
      }
      e.name = name;
    }
    if (!is_plain_name(e.name)) {
      *why = fmt::format("{}:{}: '{}' is not a file of this folder: a manifest lists names without a path", shown,
                         line_no, e.name);
      return std::nullopt;
    }
    for (const auto& before : entries)
      if (before.name == e.name) {
        *why = fmt::format("{}:{}: '{}' is listed twice", shown, line_no, e.name);
        return std::nullopt;
      }
    entries.push_back(std::move(e));
  }
  return entries;
}

std::vector<std::string> check_manifest(const std::string& manifest_path, std::vector<std::string>* names) {
  struct stat st {};
  if (lstat(manifest_path.c_str(), &st) != 0) return {fmt::format("{}: there is no manifest", manifest_path)};
  if (!S_ISREG(st.st_mode)) return {fmt::format("{}: not a regular file (a link?); not taken as a manifest", manifest_path)};
  const auto text = read_file(manifest_path);
  if (!text) return {fmt::format("{}: cannot be read", manifest_path)};
  std::string why;
  const auto entries = parse_manifest(*text, manifest_path, &why);
  if (!entries) return {why};
  if (entries->empty()) return {fmt::format("{}: lists no file", manifest_path)};
  const fs::path dir = fs::path(manifest_path).parent_path();
  std::vector<std::string> problems;
  for (const auto& e : *entries) {
    names->push_back(e.name);
    std::string hex;
    const std::string path = (dir / e.name).string();
    if (!sha256_of_file(path, &hex, &why))
      problems.push_back(why);
    else if (hex != e.sha256)
      problems.push_back(fmt::format("'{}' is not the file the manifest lists (its SHA-256 is {}, the manifest's {})",
                                     path, hex, e.sha256));
  }
  return problems;
}

const ManifestEntry* ManifestRead::find(std::string_view name) const {
  for (const auto& e : entries)
    if (e.name == name) return &e;
  return nullptr;
}

ManifestRead read_manifest(const std::string& path) {
  ManifestRead r{path, {}, {}};
  const auto text = read_file(path);
  auto entries = text ? parse_manifest(*text, path, &r.error) : std::nullopt;
  if (!text) r.error = "it cannot be read";
  if (entries) r.entries = std::move(*entries);
  return r;
}

std::vector<std::string> manifests_in(const std::string& dir, std::error_code& ec) {
  std::vector<std::string> manifests;
  const fs::directory_iterator end;
  for (auto it = fs::directory_iterator(dir, ec); !ec && it != end; it.increment(ec))
    if (it->path().extension() == ".manifest" && !it->is_symlink(ec)) manifests.push_back(it->path().string());
  std::sort(manifests.begin(), manifests.end());
  return manifests;
}

std::optional<ManifestRead> manifest_for(const std::string& path) {
  const fs::path p(path);
  const std::string dir = p.parent_path().empty() ? "." : p.parent_path().string();
  const std::string name = p.filename().string();
  std::error_code ec;
  std::optional<ManifestRead> broken;
  for (const auto& m : manifests_in(dir, ec)) {
    if (!fs::is_regular_file(fs::symlink_status(m, ec))) continue;
    ManifestRead r = read_manifest(m);
    if (!r.error.empty()) {
      if (!broken) broken = std::move(r);
      continue;
    }
    if (r.find(name)) return r;
  }
  return broken;
}

std::string mismatch(const ManifestRead& m, const std::string& path, std::string_view content) {
  if (!m.error.empty())
    return fmt::format("'{}' cannot be checked: '{}' beside it is no manifest ({})", path, m.path, m.error);
  const ManifestEntry* e = m.find(fs::path(path).filename().string());
  if (!e) return fmt::format("'{}' is not among the files {} lists", path, m.path);
  if (e->sha256 == sha256_hex(content)) return {};
  return fmt::format("'{}' is not the file {} lists: it was changed since, or another run is publishing into its "
                     "folder now (then read it again)",
                     path, m.path);
}

std::string set_mismatch(const std::string& path, std::string_view content) {
  const auto m = manifest_for(path);
  return m ? mismatch(*m, path, content) : std::string();
}

}  // namespace fbc
