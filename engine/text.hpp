// Small text helpers for diagnostics.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fbc {

std::size_t edit_distance(std::string_view a, std::string_view b);  // case-insensitive Levenshtein

// Up to n of the candidates closest to name (all at the same, smallest distance); none when nothing is close.
std::vector<std::string> nearest_names(std::string_view name, const std::vector<std::string_view>& candidates,
                                       std::size_t n = 3);

// "did you mean 'X'?" / "did you mean one of 'X', 'Y'?", or "" when nothing is close.
std::string did_you_mean(std::string_view name, const std::vector<std::string_view>& candidates);

// "a,b,,c" -> a, b, c appended to out: the name lists of --trace, --vary and trace="...".
void append_comma_list(std::string_view s, std::vector<std::string>& out);
// Every item of every argument, as append_comma_list splits them.
std::vector<std::string> comma_list(const std::vector<std::string>& args);

std::string join_quoted(const std::vector<std::string_view>& names, std::string_view sep = ", ");

// Offset of the first byte that is not part of a valid UTF-8 character (or is NUL); npos if none.
std::size_t invalid_utf8_at(std::string_view text);

}  // namespace fbc
