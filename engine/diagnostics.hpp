// Errors and warnings with the place in the source they point at.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace fbc {

struct SourceLoc {
  std::shared_ptr<const std::string> file;  // shared: every element of a file points at it
  int line = 0;                             // 1-based; 0 when there is no place in a file
  int column = 0;

  std::string str() const;  // "file:line:column" (or "file", or "")
};

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceLoc loc;
  std::string message;

  std::string str() const;  // "file:line:column: error: message"
};

class Diagnostics {
 public:
  void error(const SourceLoc& at, std::string message) { add(Severity::Error, at, std::move(message)); }
  void warning(const SourceLoc& at, std::string message) { add(Severity::Warning, at, std::move(message)); }
  void note(const SourceLoc& at, std::string message) { add(Severity::Note, at, std::move(message)); }
  void add(Severity s, const SourceLoc& at, std::string message);

  bool has_errors() const { return errors_ > 0; }
  int error_count() const { return errors_; }
  int warning_count() const { return warnings_; }
  const std::vector<Diagnostic>& all() const { return list_; }
  // Turn every warning into an error (--strict).
  void promote_warnings();

 private:
  std::vector<Diagnostic> list_;
  int errors_ = 0;
  int warnings_ = 0;
};

}  // namespace fbc
