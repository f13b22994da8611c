// Errors and warnings with the place in the source they point at.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace fbc {

// The one copy of a file name (or of a pseudo-place such as "--set Jm") that
// every SourceLoc into it points at. Kept for the life of the process: a run
// names a handful of files, and a location stays two words and a pointer.
const std::string* intern_file_name(std::string_view name);

struct SourceLoc {
  const std::string* file = nullptr;  // from intern_file_name; null: no file
  int line = 0;                       // 1-based; 0 when there is no place in a file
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

  // Only the first kMaxShown errors and warnings are kept (with their notes); the rest are counted, so a
  // chart with a hundred thousand mistakes is reported as fast as one with a few. A message longer than
  // kMaxMessage bytes (a 50 MB name echoed back) is cut.
  static constexpr int kMaxShown = 100;
  static constexpr std::size_t kMaxMessage = 1000;
  // Further errors and warnings are only counted: callers may skip working out their place and hints.
  bool full() const { return errors_ + warnings_ >= kMaxShown; }
  int dropped() const { return dropped_; }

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
  int dropped_ = 0;
  bool dropping_ = false;  // the last error or warning was dropped, and so are its notes
};

}  // namespace fbc
