// Small text helpers for diagnostics.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

namespace fbc {

// What a message is about ("int1.X (ADD REAL)"), put into words only when a
// message is written: a compile resolves half a million connections and writes
// a handful of messages. Refers to a string or a callable that outlives it.
class Subject {
 public:
  Subject(const std::string& s) : obj_(&s), make_(&copy) {}  // NOLINT: implicit by design
  template <class F, class = std::enable_if_t<std::is_invocable_r_v<std::string, const F&>>>
  Subject(const F& f)  // NOLINT: implicit by design
      : obj_(&f), make_([](const void* o) { return std::string((*static_cast<const F*>(o))()); }) {}
  std::string str() const { return make_(obj_); }

 private:
  static std::string copy(const void* o) { return *static_cast<const std::string*>(o); }
  const void* obj_;
  std::string (*make_)(const void*);
};

std::size_t edit_distance(std::string_view a, std::string_view b);  // case-insensitive Levenshtein
// edit_distance(a, b) when it is at most `limit`, else nullopt: O(limit · |a|), for hints over many names.
std::optional<std::size_t> edit_distance_within(std::string_view a, std::string_view b, std::size_t limit);

// Up to n of the candidates closest to name (all at the same, smallest distance); none when nothing is close.
std::vector<std::string> nearest_names(std::string_view name, const std::vector<std::string_view>& candidates,
                                       std::size_t n = 3);

// "did you mean 'X'?" / "did you mean one of 'X', 'Y'?", or "" when nothing is close.
std::string did_you_mean(std::string_view name, const std::vector<std::string_view>& candidates);

// "a, b,,c " -> a, b, c appended to out (spaces around an item dropped): the name lists of --trace,
// --vary and trace="...".
void append_comma_list(std::string_view s, std::vector<std::string>& out);
// Every item of every argument, as append_comma_list splits them.
std::vector<std::string> comma_list(const std::vector<std::string>& args);

std::string join_quoted(const std::vector<std::string_view>& names, std::string_view sep = ", ");

// Offset of the first byte that is not part of a valid UTF-8 character (or is NUL); npos if none.
std::size_t invalid_utf8_at(std::string_view text);

// A whole file's bytes; nullopt when it cannot be opened or read.
std::optional<std::string> read_file(const std::string& path);

// A name a chart takes (and IEC 61131-3 as well): a letter or '_' first, then letters, digits, '_'.
bool is_identifier(std::string_view s);

// A drive parameter as BICO names it: one of `kinds` ("r", "p" or "rp"), 1 to 5 digits, an optional
// [index] ("r0063", "p1503[0]"). An input reads a signal source (r or p parameter); an output
// feeds a BICO sink, which is always a p parameter.
bool is_drive_parameter(std::string_view v, std::string_view kinds);

}  // namespace fbc

template <>
struct fmt::formatter<fbc::Subject> : fmt::formatter<std::string_view> {
  auto format(const fbc::Subject& s, fmt::format_context& ctx) const {
    return fmt::formatter<std::string_view>::format(s.str(), ctx);
  }
};
