#include "engine/text.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <numeric>
#include <optional>

namespace fbc {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

namespace {

// Whether edit_distance(a, b) <= limit, and then the distance: only cells within `limit` of the
// diagonal can be, and a row past the limit ends it (a hint over a million signal names).
std::optional<std::size_t> distance_within(std::string_view a, std::string_view b, std::size_t limit,
                                           std::vector<std::size_t>& row) {
  if ((a.size() > b.size() ? a.size() - b.size() : b.size() - a.size()) > limit) return std::nullopt;
  constexpr std::size_t kFar = static_cast<std::size_t>(-1) / 2;
  row.assign(b.size() + 1, kFar);
  for (std::size_t j = 0; j <= std::min(b.size(), limit); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    const std::size_t lo = i > limit ? i - limit : 1, hi = std::min(b.size(), i + limit);
    std::size_t diag = row[lo - 1];
    row[lo - 1] = lo == 1 && i <= limit ? i : kFar;
    std::size_t best = row[lo - 1];
    for (std::size_t j = lo; j <= hi; ++j) {
      const std::size_t up = row[j];
      const bool same = std::tolower(static_cast<unsigned char>(a[i - 1])) ==
                        std::tolower(static_cast<unsigned char>(b[j - 1]));
      row[j] = std::min({up + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
      diag = up;
      best = std::min(best, row[j]);
    }
    if (hi < b.size()) row[hi + 1] = kFar;
    if (best > limit) return std::nullopt;
  }
  return row[b.size()] <= limit ? std::optional(row[b.size()]) : std::nullopt;
}

}  // namespace

std::optional<std::size_t> edit_distance_within(std::string_view a, std::string_view b, std::size_t limit) {
  std::vector<std::size_t> row;
  return distance_within(a, b, limit, row);
}

std::vector<std::string> nearest_names(std::string_view name, const std::vector<std::string_view>& candidates,
                                       std::size_t n) {
  std::vector<std::pair<std::size_t, std::string_view>> scored;
  // Short names allow one edit, longer ones about one in three.
  const std::size_t limit = std::max<std::size_t>(1, (name.size() + 1) / 3);
  std::vector<std::size_t> row;
  for (auto c : candidates)
    if (const auto d = distance_within(name, c, limit, row)) scored.emplace_back(*d, c);
  std::stable_sort(scored.begin(), scored.end(), [](auto& x, auto& y) { return x.first < y.first; });
  // Only the closest: "did you mean 'Y'" beats a list with every name two edits away.
  std::vector<std::string> out;
  for (std::size_t k = 0; k < scored.size() && k < n && scored[k].first == scored[0].first; ++k)
    out.emplace_back(scored[k].second);
  return out;
}

void append_comma_list(std::string_view s, std::vector<std::string>& out) {
  for (std::size_t start = 0; start < s.size();) {
    const std::size_t comma = std::min(s.find(',', start), s.size());
    std::string_view item = s.substr(start, comma - start);  // "n_r, n_em": the spaces are no part of a name
    while (!item.empty() && std::isspace(static_cast<unsigned char>(item.front()))) item.remove_prefix(1);
    while (!item.empty() && std::isspace(static_cast<unsigned char>(item.back()))) item.remove_suffix(1);
    if (!item.empty()) out.emplace_back(item);
    start = comma + 1;
  }
}

std::vector<std::string> comma_list(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  for (const auto& a : args) append_comma_list(a, out);
  return out;
}

std::string join_quoted(const std::vector<std::string_view>& names, std::string_view sep) {
  std::string s;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (k) s += sep;
    s += '\'';
    s += names[k];
    s += '\'';
  }
  return s;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string_view>& candidates) {
  const auto near = nearest_names(name, candidates);
  if (near.empty()) return {};
  std::vector<std::string_view> v(near.begin(), near.end());
  return (v.size() == 1 ? "did you mean " : "did you mean one of ") + join_quoted(v) + "?";
}

std::size_t invalid_utf8_at(std::string_view s) {
  for (std::size_t k = 0; k < s.size();) {
    // Chart text is nearly all ASCII: eight bytes at a time while none has its top bit set or is NUL.
    if (k + 8 <= s.size()) {
      std::uint64_t w;
      std::memcpy(&w, s.data() + k, 8);
      constexpr std::uint64_t kOnes = 0x0101010101010101u, kTops = 0x8080808080808080u;
      if (((w | ((w - kOnes) & ~w)) & kTops) == 0) {
        k += 8;
        continue;
      }
    }
    const auto c = static_cast<unsigned char>(s[k]);
    if (c == 0) return k;
    if (c < 0x80) {
      ++k;
      continue;
    }
    const std::size_t n = (c & 0xE0) == 0xC0 ? 1 : (c & 0xF0) == 0xE0 ? 2 : (c & 0xF8) == 0xF0 ? 3 : 0;
    if (n == 0 || k + n >= s.size()) return k;
    std::uint32_t cp = c & (0x3Fu >> n);
    for (std::size_t j = 1; j <= n; ++j) {
      const auto d = static_cast<unsigned char>(s[k + j]);
      if ((d & 0xC0) != 0x80) return k;
      cp = cp << 6 | (d & 0x3Fu);
    }
    const std::uint32_t min = n == 1 ? 0x80 : n == 2 ? 0x800 : 0x10000;
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return k;  // overlong, too large, surrogate
    k += n + 1;
  }
  return std::string_view::npos;
}

bool is_drive_parameter(std::string_view v, std::string_view kinds) {
  std::size_t k = 1;
  while (k < v.size() && v[k] >= '0' && v[k] <= '9') ++k;
  bool ok = !v.empty() && kinds.find(v[0]) != std::string_view::npos && k > 1 && k <= 6;
  if (ok && k < v.size()) {
    std::size_t j = k + 1;
    while (j < v.size() && v[j] >= '0' && v[j] <= '9') ++j;
    ok = v[k] == '[' && j > k + 1 && j + 1 == v.size() && v[j] == ']';
  }
  return ok;
}

bool is_identifier(std::string_view s) {
  return !s.empty() && (std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_') &&
         std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::optional<std::string> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return std::move(text).str();
}

}  // namespace fbc
