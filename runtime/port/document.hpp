// A small document model (headings, paragraphs, lists, tables) rendered as
// Markdown or HTML, so the port sheet is written once and reads the same in both.
#pragma once

#include <string>
#include <vector>

namespace fbc::port {

class Document {
 public:
  void heading(int level, std::string text);
  void para(std::string text);
  void list(std::vector<std::string> items, bool ordered = false);
  void table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows);

  std::string markdown() const;
  std::string html(const std::string& title) const;

 private:
  struct Element {
    enum class Kind { Heading, Para, List, Table } kind;
    int level = 0;
    bool ordered = false;
    std::vector<std::string> text;               // heading/para: one; list: items; table: header
    std::vector<std::vector<std::string>> rows;  // table
  };
  std::vector<Element> elements_;
};

// Text in `backticks` becomes code in both renderings; nothing else is markup.
std::string html_escape(const std::string& s);

}  // namespace fbc::port
