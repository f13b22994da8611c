#include "runtime/io/trace_mat.hpp"

#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>

#include <fmt/format.h>
#include <matio.h>

#include "runtime/io/output.hpp"
#include "runtime/io/version.hpp"

namespace fbc {

namespace {

constexpr std::size_t kMaxNameLength = 63;  // MATLAB's namelengthmax

bool is_ascii_letter(char ch) { return (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z'); }

// The file's own variables and MATLAB's keywords (iskeyword): no signal's variable may take them.
std::set<std::string> reserved_names() {
  return {"time",   "signals", "variables", "units",    "provenance", "break",     "case",      "catch",
          "classdef", "continue", "else",  "elseif",   "end",        "for",       "function",  "global",
          "if",     "otherwise", "parfor", "persistent", "return",   "spmd",      "switch",    "try",
          "while"};
}

// UTF-16 code units of UTF-8 text, which MATLAB's char holds; a byte that starts no character is U+FFFD.
std::u16string utf16(std::string_view s) {
  std::u16string out;
  for (std::size_t k = 0; k < s.size();) {
    const auto b = static_cast<unsigned char>(s[k]);
    const int more = b < 0x80 ? 0 : (b & 0xE0) == 0xC0 ? 1 : (b & 0xF0) == 0xE0 ? 2 : (b & 0xF8) == 0xF0 ? 3 : -1;
    char32_t cp = more == 0 ? b : more == 1 ? b & 0x1F : more == 2 ? b & 0x0F : b & 0x07;
    bool ok = more >= 0 && k + static_cast<std::size_t>(more) < s.size();
    for (int m = 1; ok && m <= more; ++m) {
      const auto c = static_cast<unsigned char>(s[k + static_cast<std::size_t>(m)]);
      ok = (c & 0xC0) == 0x80;
      cp = (cp << 6) | (c & 0x3F);
    }
    if (!ok) {
      out += u'\uFFFD';
      ++k;
      continue;
    }
    k += static_cast<std::size_t>(more) + 1;
    if (cp >= 0x10000) {
      out += static_cast<char16_t>(0xD800 + ((cp - 0x10000) >> 10));
      out += static_cast<char16_t>(0xDC00 + ((cp - 0x10000) & 0x3FF));
    } else {
      out += static_cast<char16_t>(cp);
    }
  }
  return out;
}

struct VarFree {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarFree>;

// An N×1 double column; the values stay the caller's (matio neither copies nor frees them).
Var column_var(const std::string& name, const double* values, std::size_t rows) {
  std::size_t dims[2] = {rows, 1};
  return Var(Mat_VarCreate(name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, const_cast<double*>(values),
                           MAT_F_DONT_COPY_DATA));
}

// A 1×K char of `text` ('' as 0×0, as MATLAB writes it); matio copies the characters.
Var char_var(const char* name, std::string_view text) {
  std::u16string u = utf16(text);
  std::size_t dims[2] = {u.empty() ? 0u : 1u, u.size()};
  return Var(Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT16, 2, dims, u.empty() ? nullptr : u.data(), 0));
}

// An M×1 cell of char; the cell frees its texts.
Var cell_var(const char* name, const std::vector<std::string>& texts) {
  std::size_t dims[2] = {texts.size(), 1};
  Var cell(Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0));
  for (std::size_t k = 0; cell && k < texts.size(); ++k) {
    Var text = char_var(nullptr, texts[k]);
    if (!text) return nullptr;
    Mat_VarSetCell(cell.get(), static_cast<int>(k), text.release());
  }
  return cell;
}

std::uint64_t padded(std::uint64_t n) { return (n + 7) / 8 * 8; }

// Bytes of `v`'s array element after its 8-byte tag, as the v5 format lays it out uncompressed:
// flags, dimensions, name (within its tag when at most 4 bytes), then the data or the cells.
std::uint64_t element_bytes(const matvar_t* v) {
  const std::size_t name = v->name ? std::strlen(v->name) : 0;
  std::uint64_t n = 16 + 8 + padded(4 * static_cast<std::uint64_t>(v->rank)) + (name <= 4 ? 8 : 8 + padded(name));
  if (v->class_type != MAT_C_CELL) return n + 8 + padded(v->nbytes);
  const auto* const* cells = static_cast<const matvar_t* const*>(v->data);
  for (std::size_t k = 0; v->data_size && k < v->nbytes / v->data_size; ++k) n += 8 + element_bytes(cells[k]);
  return n;
}

}  // namespace

std::vector<std::string> mat_variable_names(const std::vector<std::string>& signals) {
  std::set<std::string> taken = reserved_names();
  std::vector<std::string> out;
  for (const std::string& s : signals) {
    std::string n;
    for (const char ch : s) {
      const auto u = static_cast<unsigned char>(ch);
      if ((u & 0xC0) == 0x80) continue;  // the rest of a UTF-8 character: one '_' for it
      n += is_ascii_letter(ch) || (ch >= '0' && ch <= '9') || ch == '_' ? ch : '_';
    }
    if (n.empty() || !is_ascii_letter(n[0])) n.insert(0, "x");
    n.resize(std::min(n.size(), kMaxNameLength));
    std::string name = n;
    for (int k = 2; taken.count(name); ++k) {
      const std::string suffix = fmt::format("_{}", k);
      name = n.substr(0, kMaxNameLength - suffix.size()) + suffix;
    }
    taken.insert(name);
    out.push_back(std::move(name));
  }
  return out;
}

bool write_trace_mat(const std::string& path, const MatTrace& t, std::string* why) {
  if (t.rows > static_cast<std::size_t>(kMatMaxRows)) {
    *why = fmt::format("{} rows are more than a MAT v5 variable holds ({} rows of doubles)", t.rows, kMatMaxRows);
    return false;
  }
  std::vector<std::string> signals, units;
  for (const MatColumn& c : t.columns) {
    signals.push_back(c.name);
    units.push_back(c.unit);
  }
  const std::vector<std::string> names = mat_variable_names(signals);
  std::vector<Var> vars;
  vars.push_back(column_var("time", t.time, t.rows));
  for (std::size_t c = 0; c < t.columns.size(); ++c) vars.push_back(column_var(names[c], t.columns[c].values, t.rows));
  vars.push_back(cell_var("signals", signals));
  vars.push_back(cell_var("variables", names));
  vars.push_back(cell_var("units", units));
  vars.push_back(char_var("provenance", t.provenance));
  std::uint64_t expected = 128;  // the header: text, subsystem offset, version, byte order
  for (const Var& v : vars) {
    if (!v) {
      *why = "out of memory making its variables";
      return false;
    }
    expected += 8 + element_bytes(v.get());
    if (8 + element_bytes(v.get()) > static_cast<std::uint64_t>(kMatVariableBytes)) {
      *why = fmt::format("variable '{}' would take more than the {} bytes a MAT v5 variable may", v->name,
                         kMatVariableBytes);
      return false;
    }
  }
  const std::string header = fmt::format("MATLAB 5.0 MAT-file, Created by: fbchart {}", version());
  errno = 0;
  mat_t* mat = Mat_CreateVer(path.c_str(), header.c_str(), MAT_FT_MAT5);
  if (!mat) {
    *why = errno ? std::strerror(errno) : "libmatio cannot create it";
    return false;
  }
  bool written = true;
  for (const Var& v : vars) written = written && Mat_VarWrite(mat, v.get(), MAT_COMPRESSION_NONE) == MATIO_E_NO_ERROR;
  errno = 0;
  const bool closed = Mat_Close(mat) == MATIO_E_NO_ERROR;
  const int close_errno = errno;
  // libmatio does not check its writes: a short one (a full disk) shows as a file shorter than its layout.
  struct stat st {};
  const bool whole = stat(path.c_str(), &st) == 0 && static_cast<std::uint64_t>(st.st_size) == expected;
  if (written && closed && whole) return true;
  struct statvfs fs {};
  const bool full = statvfs(path.c_str(), &fs) == 0 && fs.f_bavail == 0;
  if (!closed && close_errno) *why = std::strerror(close_errno);
  else if (!written) *why = "libmatio refused one of its variables";
  else
    *why = fmt::format("{}libmatio wrote {} of its {} bytes", full ? "No space left on device: " : "",
                       static_cast<std::uint64_t>(st.st_size), expected);
  return false;
}

bool add_trace_mat(OutputSet& set, const std::string& name, const MatTrace& t, std::string* why) {
  // Created here, exclusively, in the staging folder only fbchart can write: libmatio opens it again by name.
  std::FILE* staged = set.create(name, why);
  if (!staged) return false;
  std::fclose(staged);
  std::string reason;
  if (write_trace_mat(set.staging_path(name), t, &reason)) return true;
  *why = fmt::format("cannot write '{}': {}", set.path(name), reason);
  return false;
}

TraceMatColumns::TraceMatColumns(int fd, std::vector<SignalInfo> signals, std::int64_t base_clock_ns,
                                 std::size_t rows)
    : fd_(fd), signals_(std::move(signals)), base_clock_ns_(base_clock_ns), capacity_(rows) {}

void TraceMatColumns::put(std::size_t column, std::size_t n) {
  const char* p = reinterpret_cast<const char*>(column_.data());
  std::size_t left = n * sizeof(double);
  auto at = static_cast<off_t>((column * capacity_ + taken_) * sizeof(double));
  while (left > 0 && !error_) {
    const ssize_t w = pwrite(fd_, p, left, at);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      error_ = w < 0 ? errno : EIO;
      return;
    }
    p += w;
    at += w;
    left -= static_cast<std::size_t>(w);
  }
}

void TraceMatColumns::take(const std::int64_t* ticks, const double* values, std::size_t n) {
  n = std::min(n, capacity_ - taken_);
  if (error_ || n == 0) return;
  column_.resize(n);
  for (std::size_t r = 0; r < n; ++r) column_[r] = trace_seconds(ticks[r] * base_clock_ns_);
  put(0, n);
  const std::size_t w = signals_.size();
  for (std::size_t c = 0; c < w; ++c) {
    for (std::size_t r = 0; r < n; ++r) column_[r] = values[r * w + c];
    put(c + 1, n);
  }
  taken_ += n;
}

bool TraceMatColumns::write(OutputSet& set, const std::string& name, const std::string& provenance,
                            std::string* why) const {
  if (error_) {
    *why = fmt::format("cannot write '{}': {}", set.path(name), std::strerror(error_));
    return false;
  }
  // Up to the last column's last row: all of it was written, so no page of the map lies beyond the file.
  const std::size_t bytes = (signals_.size() * capacity_ + taken_) * sizeof(double);
  void* map = taken_ ? mmap(nullptr, bytes, PROT_READ, MAP_SHARED, fd_, 0) : nullptr;
  if (map == MAP_FAILED) {
    *why = fmt::format("cannot write '{}': cannot map its columns: {}", set.path(name), std::strerror(errno));
    return false;
  }
  const auto* columns = static_cast<const double*>(map);
  MatTrace t;
  t.rows = taken_;
  t.time = columns;
  for (std::size_t c = 0; c < signals_.size(); ++c)
    t.columns.push_back({signals_[c].name, signals_[c].unit, columns ? columns + (c + 1) * capacity_ : nullptr});
  t.provenance = provenance;
  const bool ok = add_trace_mat(set, name, t, why);
  if (map) munmap(map, bytes);
  return ok;
}

}  // namespace fbc
