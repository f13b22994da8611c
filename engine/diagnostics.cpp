#include "engine/diagnostics.hpp"

#include <mutex>
#include <set>

#include <fmt/format.h>

namespace fbc {

const std::string* intern_file_name(std::string_view name) {
  static std::mutex m;
  static std::set<std::string, std::less<>> names;  // nodes stay put: the pointers handed out stay valid
  const std::lock_guard<std::mutex> lock(m);
  auto it = names.find(name);
  if (it == names.end()) it = names.emplace(name).first;
  return &*it;
}

std::string SourceLoc::str() const {
  if (!file) return {};
  if (line <= 0) return *file;
  return fmt::format("{}:{}:{}", *file, line, column);
}

std::string Diagnostic::str() const {
  const char* kind = severity == Severity::Error ? "error" : severity == Severity::Warning ? "warning" : "note";
  const std::string where = loc.str();
  return where.empty() ? fmt::format("{}: {}", kind, message) : fmt::format("{}: {}: {}", where, kind, message);
}

void Diagnostics::add(Severity s, const SourceLoc& at, std::string message) {
  if (s != Severity::Note) dropping_ = full();
  if (s == Severity::Error) ++errors_;
  if (s == Severity::Warning) ++warnings_;
  if (dropping_) {
    if (s != Severity::Note) ++dropped_;
    return;
  }
  if (message.size() > kMaxMessage) {
    const std::size_t size = message.size();
    std::size_t cut = kMaxMessage;
    while (cut > 0 && (static_cast<unsigned char>(message[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
    message = fmt::format("{}... ({} bytes cut)", message.substr(0, cut), size - cut);
  }
  list_.push_back({s, at, std::move(message)});
}

void Diagnostics::promote_warnings() {
  for (auto& d : list_)
    if (d.severity == Severity::Warning) d.severity = Severity::Error;
  errors_ += warnings_;  // the dropped ones too
  warnings_ = 0;
}

}  // namespace fbc
