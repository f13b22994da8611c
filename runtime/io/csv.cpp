#include "runtime/io/csv.hpp"

#include <cctype>

#include <charconv>
#include <cmath>

#include <fmt/format.h>

namespace fbc {

namespace {

// ';' when the header line has one outside quotes.
char separator_of(std::string_view header) {
  bool quoted = false;
  for (const char ch : header) {
    if (ch == '"') quoted = !quoted;
    if (ch == ';' && !quoted) return ';';
  }
  return ',';
}

// Empty, or why the line is no CSV: a quoted field must end at its closing quote ("2"9 would
// silently be 2, a header "u"junk would name column u).
std::string split(std::string_view line, CsvRow& row) {
  row.fields.clear();
  row.columns.clear();
  for (std::size_t f = 0;;) {
    std::size_t end = f;
    std::string_view field;
    if (f < line.size() && line[f] == '"') {
      const std::size_t close = line.find('"', f + 1);
      if (close == std::string_view::npos)
        return fmt::format("{}: a quoted field without its closing quote", f + 1);
      field = line.substr(f + 1, close - f - 1);
      end = close + 1;
      if (end < line.size() && line[end] != row.separator)
        return fmt::format("{}: '{}' after the closing quote of \"{}\": a quoted field ends at its quote, then "
                           "comes the separator '{}'",
                           end + 1, line.substr(end, line.find(row.separator, end) - end), field, row.separator);
      end = end < line.size() ? end : std::string_view::npos;
    } else {
      end = line.find(row.separator, f);
      field = line.substr(f, end == std::string_view::npos ? std::string_view::npos : end - f);
    }
    row.fields.push_back(field);
    row.columns.push_back(static_cast<int>(f) + 1);
    if (end == std::string_view::npos) break;
    f = end + 1;
  }
  return {};
}

}  // namespace

std::string read_csv(std::string_view text, const std::string& path,
                     const std::function<void(std::string_view comment)>& on_comment,
                     const std::function<std::string(const CsvRow& row, bool header)>& on_row) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  CsvRow row;
  std::size_t width = 0;
  bool header = true;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++row.line;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.starts_with('#')) {
      line.remove_prefix(1);
      if (line.starts_with(' ')) line.remove_prefix(1);
      on_comment(line);
      continue;
    }
    if (line.empty()) continue;
    if (header) row.separator = separator_of(line);
    if (const std::string bad = split(line, row); !bad.empty()) return fmt::format("{}:{}:{}", path, row.line, bad);
    if (header)
      width = row.fields.size();
    else if (row.fields.size() != width)
      return fmt::format("{}:{}: {} fields, the header has {}", path, row.line, row.fields.size(), width);
    if (std::string stop = on_row(row, header); !stop.empty()) return stop;
    header = false;
  }
  if (header) return fmt::format("{}: empty: no header line", path);
  return {};
}

std::string error_line(std::string_view message, std::string_view path) {
  if (path.empty() || !message.starts_with(path) || message.size() <= path.size() || message[path.size()] != ':')
    return "error: " + std::string(message);
  std::size_t at = path.size();
  for (int part = 0; part < 2 && at + 1 < message.size() && message[at] == ':' &&
                     std::isdigit(static_cast<unsigned char>(message[at + 1]));
       ++part) {
    ++at;
    while (at < message.size() && std::isdigit(static_cast<unsigned char>(message[at]))) ++at;
  }
  if (!message.substr(at).starts_with(": ")) return "error: " + std::string(message);
  return std::string(message.substr(0, at + 2)) + "error: " + std::string(message.substr(at + 2));
}

bool csv_number(std::string_view s, char separator, double* v) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  if (s.starts_with('+')) s.remove_prefix(1);
  if (s.empty()) return false;
  char buf[64];
  if (separator == ';' && s.find(',') != std::string_view::npos) {
    // A decimal comma: one of them, and no point beside it (1.234,5 is not a number here).
    if (s.size() >= sizeof buf || s.find(',') != s.rfind(',') || s.find('.') != std::string_view::npos) return false;
    s.copy(buf, s.size());
    buf[s.find(',')] = '.';
    s = std::string_view(buf, s.size());
  }
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *v);
  return ec == std::errc() && end == s.data() + s.size() && std::isfinite(*v);
}

}  // namespace fbc
