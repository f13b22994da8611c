#include "runtime/port/document.hpp"

#include <fmt/format.h>

namespace fbc::port {

namespace {

// Markdown table cells: a '|' would end the cell.
std::string md_cell(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '|' ? std::string("\\|") : std::string(1, c);
  return o;
}

// `code` spans to <code>, the rest escaped.
std::string html_inline(const std::string& s) {
  std::string o;
  bool code = false;
  std::string run;
  for (char c : s) {
    if (c == '`') {
      o += html_escape(run);
      run.clear();
      o += code ? "</code>" : "<code>";
      code = !code;
    } else {
      run += c;
    }
  }
  o += html_escape(run);
  if (code) o += "</code>";
  return o;
}

}  // namespace

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

void Document::heading(int level, std::string text) {
  elements_.push_back({Element::Kind::Heading, level, false, {std::move(text)}, {}});
}
void Document::para(std::string text) { elements_.push_back({Element::Kind::Para, 0, false, {std::move(text)}, {}}); }
void Document::list(std::vector<std::string> items, bool ordered) {
  elements_.push_back({Element::Kind::List, 0, ordered, std::move(items), {}});
}
void Document::table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
  elements_.push_back({Element::Kind::Table, 0, false, std::move(header), std::move(rows)});
}

std::string Document::markdown() const {
  std::string o;
  for (const auto& e : elements_) {
    if (!o.empty()) o += '\n';
    switch (e.kind) {
      case Element::Kind::Heading: o += std::string(static_cast<std::size_t>(e.level), '#') + " " + e.text[0] + "\n"; break;
      case Element::Kind::Para: o += e.text[0] + "\n"; break;
      case Element::Kind::List:
        for (std::size_t k = 0; k < e.text.size(); ++k)
          o += (e.ordered ? fmt::format("{}. ", k + 1) : std::string("- ")) + e.text[k] + "\n";
        break;
      case Element::Kind::Table: {
        std::string head = "|", rule = "|";
        for (const auto& h : e.text) head += " " + md_cell(h) + " |", rule += "---|";
        o += head + "\n" + rule + "\n";
        for (const auto& r : e.rows) {
          std::string line = "|";
          for (const auto& c : r) line += " " + md_cell(c) + " |";
          o += line + "\n";
        }
        break;
      }
    }
  }
  return o;
}

std::string Document::html(const std::string& title) const {
  std::string o = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>\n"
      "body {{ font-family: sans-serif; max-width: 70em; margin: 2em auto; }}\n"
      "table {{ border-collapse: collapse; margin: 0.5em 0; }}\n"
      "th, td {{ border: 1px solid #999; padding: 0.2em 0.6em; text-align: left; vertical-align: top; }}\n"
      "th {{ background: #eee; }}\ncode {{ background: #f4f4f4; }}\n</style>\n</head>\n<body>\n",
      html_escape(title));
  for (const auto& e : elements_) {
    switch (e.kind) {
      case Element::Kind::Heading: o += fmt::format("<h{0}>{1}</h{0}>\n", e.level, html_inline(e.text[0])); break;
      case Element::Kind::Para: o += "<p>" + html_inline(e.text[0]) + "</p>\n"; break;
      case Element::Kind::List:
        o += e.ordered ? "<ol>\n" : "<ul>\n";
        for (const auto& i : e.text) o += "<li>" + html_inline(i) + "</li>\n";
        o += e.ordered ? "</ol>\n" : "</ul>\n";
        break;
      case Element::Kind::Table:
        o += "<table>\n<tr>";
        for (const auto& h : e.text) o += "<th>" + html_inline(h) + "</th>";
        o += "</tr>\n";
        for (const auto& r : e.rows) {
          o += "<tr>";
          for (const auto& c : r) o += "<td>" + html_inline(c) + "</td>";
          o += "</tr>\n";
        }
        o += "</table>\n";
        break;
    }
  }
  return o + "</body>\n</html>\n";
}

}  // namespace fbc::port
