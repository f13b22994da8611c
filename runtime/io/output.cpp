#include "runtime/io/output.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>

#include <fmt/format.h>

#include "runtime/io/manifest.hpp"
#include "runtime/io/sha256.hpp"

namespace fbc {

namespace fs = std::filesystem;

namespace {

// ---- what a stop by signal removes ------------------------------------------
// The handler may only use async-signal-safe calls: the paths are kept in
// fixed arrays, claimed and released with atomics, never allocated.

enum : int { kFree = 0, kClaimed = 1, kFolder = 2, kFile = 3 };

struct Temporary {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};

Temporary g_temporaries[64];

// set_stop_note's text, written once before a stop can need it.
char g_stop_note[2 * PATH_MAX];
std::atomic<bool> g_stop_note_set{false};

int register_temporary(const std::string& path, bool folder) {
  if (path.size() >= PATH_MAX) return -1;
  for (int k = 0; k < 64; ++k) {
    int expected = kFree;
    if (!g_temporaries[k].state.compare_exchange_strong(expected, kClaimed)) continue;
    std::memcpy(g_temporaries[k].path, path.c_str(), path.size() + 1);
    g_temporaries[k].state.store(folder ? kFolder : kFile);
    return k;
  }
  return -1;  // more than 64 at once: not removed on a stop (never the case: a command stages one set)
}

void unregister_temporary(int k) {
  if (k >= 0) g_temporaries[k].state.store(kFree);
}

// A staging folder holds plain files only.
void remove_folder_on_stop(const char* path) {
  const int fd = open(path, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  alignas(8) char buf[4096];
  for (;;) {
    const long n = syscall(SYS_getdents64, fd, buf, sizeof buf);
    if (n <= 0) break;
    for (long off = 0; off < n;) {
      const auto* d = reinterpret_cast<const dirent64*>(buf + off);
      if (std::strcmp(d->d_name, ".") != 0 && std::strcmp(d->d_name, "..") != 0) unlinkat(fd, d->d_name, 0);
      off += d->d_reclen;
    }
  }
  close(fd);
  rmdir(path);
}

void write_stderr(const char* s) {
  for (std::size_t n = std::strlen(s); n > 0;) {
    const ssize_t w = write(2, s, n);
    if (w <= 0) return;
    s += w;
    n -= static_cast<std::size_t>(w);
  }
}

extern "C" void on_stop(int sig) {
  const int saved = errno;
  for (Temporary& t : g_temporaries) {
    const int s = t.state.load();
    if (s == kFolder) remove_folder_on_stop(t.path);
    if (s == kFile) unlink(t.path);
  }
  write_stderr(sig == SIGINT    ? "\nfbchart: stopped by SIGINT"
               : sig == SIGTERM ? "fbchart: stopped by SIGTERM"
                                : "fbchart: stopped by SIGHUP");
  write_stderr(g_stop_note_set.load() ? g_stop_note
                                      : "; nothing of this run was published, its temporary files are removed\n");
  errno = saved;
  signal(sig, SIG_DFL);
  raise(sig);
}

// Holds SIGINT, SIGTERM and SIGHUP back while a set is moved into place, so a
// stop cannot leave half of one.
class HoldStops {
 public:
  HoldStops() {
    sigset_t s;
    sigemptyset(&s);
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&s, sig);
    pthread_sigmask(SIG_BLOCK, &s, &old_);
  }
  ~HoldStops() { pthread_sigmask(SIG_SETMASK, &old_, nullptr); }

 private:
  sigset_t old_;
};

// An exclusive lock on a folder between fbchart processes (flock: released when the process ends).
class FolderLock {
 public:
  explicit FolderLock(const std::string& dir) : fd_(open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)) {
    if (fd_ >= 0)
      while (flock(fd_, LOCK_EX) != 0 && errno == EINTR) {
      }
  }
  ~FolderLock() {
    if (fd_ >= 0) close(fd_);
  }

 private:
  int fd_;
};

mode_t default_mode(mode_t m) {
  const mode_t mask = umask(0);
  umask(mask);
  return m & ~mask;
}

std::string error_text() { return std::strerror(errno); }

enum class Kind { Absent, Folder, Link, Other, Error };

Kind kind_of(const std::string& path) {
  struct stat st;
  if (lstat(path.c_str(), &st) != 0) return errno == ENOENT ? Kind::Absent : Kind::Error;
  if (S_ISLNK(st.st_mode)) return Kind::Link;
  return S_ISDIR(st.st_mode) ? Kind::Folder : Kind::Other;
}

bool exists_no_follow(const std::string& path) {
  struct stat st;
  return lstat(path.c_str(), &st) == 0;
}

// A folder where the set has a file (out/trace.csv/ holding the user's files): never replaced,
// with --force or without, nor anything in it.
std::string folder_in_the_way_text(const std::string& f) {
  return fmt::format("'{}' is a folder, not a file of an earlier run: fbchart replaces only the files it writes, "
                     "never a folder or what is in it; move it, or choose another --out",
                     f);
}

// Writes all of `content` to `fd`; errors name `shown`, the path the user knows.
bool write_whole(int fd, std::string_view content, const std::string& shown, std::string* why) {
  for (std::size_t done = 0; done < content.size();) {
    const ssize_t w = write(fd, content.data() + done, content.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      *why = fmt::format("cannot write '{}': {}", shown, w < 0 ? error_text() : "nothing written");
      return false;
    }
    done += static_cast<std::size_t>(w);
  }
  return true;
}

// write_whole, then closes `fd`.
bool write_all(int fd, std::string_view content, const std::string& shown, std::string* why) {
  if (!write_whole(fd, content, shown, why)) {
    close(fd);
    return false;
  }
  if (close(fd) != 0) {
    *why = fmt::format("cannot write '{}': {}", shown, error_text());
    return false;
  }
  return true;
}

// A new file: never an existing one, never through a link.
int create_new(const std::string& path, int access = O_WRONLY) {
  return open(path.c_str(), access | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
}

// renameat2 where the file system has it; otherwise the caller's lock keeps the check and the rename together.
int rename_no_replace(const std::string& from, const std::string& to) {
  if (renameat2(AT_FDCWD, from.c_str(), AT_FDCWD, to.c_str(), RENAME_NOREPLACE) == 0) return 0;
  if (errno != EINVAL && errno != ENOSYS) return -1;
  if (exists_no_follow(to)) {
    errno = EEXIST;
    return -1;
  }
  return rename(from.c_str(), to.c_str());
}

// `dir` with no trailing separator; "." for an empty path.
std::string normal_dir(const std::string& dir) {
  std::string d = dir.empty() ? "." : dir;
  while (d.size() > 1 && d.back() == '/') d.pop_back();
  return d;
}

bool same_file(const std::string& a, const std::string& b) {
  struct stat x, y;
  return stat(a.c_str(), &x) == 0 && stat(b.c_str(), &y) == 0 && x.st_dev == y.st_dev && x.st_ino == y.st_ino;
}

}  // namespace

void remove_temporaries_on_stop() {
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, sig);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
    struct sigaction old {};
    // A stop that the caller chose to ignore (nohup, a background job) stays ignored.
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(sig, &sa, nullptr);
  }
}

void set_stop_note(const std::string& note) {
  const std::string line = "; " + note.substr(0, sizeof g_stop_note - 4) + "\n";
  g_stop_note_set.store(false);
  std::memcpy(g_stop_note, line.c_str(), line.size() + 1);
  g_stop_note_set.store(true);
}

std::unique_ptr<OutputSet> OutputSet::open(const std::string& dir_arg, const OutputFamily& family, bool force,
                                           std::string* why) {
  if (dir_arg.empty()) {
    // An empty --out is a slip (an unset shell variable), not the current folder.
    *why = "the output folder is empty (--out ''): name a folder, or '.' for the current one";
    return nullptr;
  }
  std::unique_ptr<OutputSet> s(new OutputSet);
  s->dir_ = normal_dir(dir_arg);
  s->manifest_ = family.manifest;
  s->family_ = family.files;
  s->family_.push_back(family.manifest);
  s->force_ = force;
  const std::string& dir = s->dir_;
  switch (kind_of(dir)) {
    case Kind::Link:
      *why = fmt::format("output folder '{}' is a symbolic link; fbchart does not write through links: name the folder "
                         "it points to",
                         dir);
      return nullptr;
    case Kind::Other:
      *why = fmt::format("output folder '{}' is a file; name a folder", dir);
      return nullptr;
    case Kind::Error:
      *why = fmt::format("cannot create output folder '{}': {}", dir, error_text());
      return nullptr;
    case Kind::Absent: {
      std::error_code ec;
      const fs::path parent = fs::path(dir).parent_path();
      if (!parent.empty()) fs::create_directories(parent, ec);
      if (ec) {
        *why = fmt::format("cannot create output folder '{}': {}", dir, ec.message());
        return nullptr;
      }
      break;
    }
    case Kind::Folder:
      if (access(dir.c_str(), W_OK) != 0) {
        *why = fmt::format("output folder '{}' is not writable", dir);
        return nullptr;
      }
      if (const std::string f = s->folder_in_the_way(); !f.empty()) {
        *why = folder_in_the_way_text(f);
        return nullptr;
      }
      if (!force)
        for (const auto& f : s->family_)
          if (exists_no_follow(s->path(f))) {
            *why = fmt::format("'{}' already exists; pass --force to overwrite it, or choose another --out", s->path(f));
            return nullptr;
          }
      break;
  }
  // The staging folder: beside the target where its parent may be written, else inside it.
  const fs::path p(dir);
  const std::string parent = p.has_parent_path() ? p.parent_path().string() : ".";
  std::string tmpl = (fs::path(parent) / ("." + p.filename().string() + ".fbchart-XXXXXX")).string();
  // A stop between making the folder and registering it would leave it behind: held off until then.
  const HoldStops hold;
  if (mkdtemp(tmpl.data())) {
    s->stage_ = tmpl;
  } else if (kind_of(dir) == Kind::Folder) {
    tmpl = (fs::path(dir) / ".fbchart-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) {
      *why = fmt::format("cannot create a temporary folder in output folder '{}': {}", dir, error_text());
      return nullptr;
    }
    s->stage_ = tmpl;
    s->inside_ = true;
  } else {
    *why = fmt::format("cannot create output folder '{}': {}", dir, error_text());
    return nullptr;
  }
  s->registration_ = register_temporary(s->stage_, true);
  return s;
}

OutputSet::~OutputSet() {
  if (published_ || stage_.empty()) return;
  std::error_code ec;
  fs::remove_all(stage_, ec);
  unregister_temporary(registration_);
}

std::string OutputSet::path(const std::string& name) const { return (fs::path(dir_) / name).string(); }

bool OutputSet::add(const std::string& name, std::string_view content, std::string* why) {
  const int fd = create_new((fs::path(stage_) / name).string());
  if (fd < 0) {
    *why = fmt::format("cannot write '{}': {}", path(name), error_text());
    return false;
  }
  staged_.push_back(name);
  return write_all(fd, content, path(name), why);
}

std::string OutputSet::staging_path(const std::string& name) const { return (fs::path(stage_) / name).string(); }

// A new file in the staging folder as a stream, listed as staged or as scratch; null with why.
std::FILE* OutputSet::open_new(const std::string& name, bool scratch, std::string* why) {
  const int fd = create_new(staging_path(name), scratch ? O_RDWR : O_WRONLY);
  std::FILE* f = fd < 0 ? nullptr : fdopen(fd, scratch ? "w+b" : "wb");
  if (!f) {
    *why = scratch ? fmt::format("cannot write a working file beside '{}': {}", dir_, error_text())
                   : fmt::format("cannot write '{}': {}", path(name), error_text());
    if (fd >= 0) close(fd);
    return nullptr;
  }
  (scratch ? scratch_ : staged_).push_back(name);
  return f;
}

std::string OutputSet::folder_in_the_way() const {
  for (const auto& f : family_)
    if (kind_of(path(f)) == Kind::Folder) return path(f);
  return {};
}

std::FILE* OutputSet::create(const std::string& name, std::string* why) { return open_new(name, false, why); }

std::FILE* OutputSet::scratch(const std::string& name, std::string* why) { return open_new(name, true, why); }

bool OutputSet::publish(std::string* why) {
  for (const auto& f : scratch_) unlink(staging_path(f).c_str());
  // The manifest, from what was staged (read back: a trace is written as a stream), before signals are held.
  std::vector<ManifestEntry> entries;
  for (const auto& f : staged_) {
    entries.push_back({f, ""});
    if (!sha256_of_file(staging_path(f), &entries.back().sha256, why)) return false;
  }
  if (!add(manifest_, manifest_text(entries), why)) return false;
  staged_.pop_back();  // published last, on its own
  const HoldStops hold;
  const fs::path p(dir_);
  FolderLock lock(p.has_parent_path() ? p.parent_path().string() : ".");
  const Kind k = kind_of(dir_);
  if (k == Kind::Link || k == Kind::Other || k == Kind::Error) {
    *why = fmt::format("output folder '{}' was replaced by {} while this run ran; nothing of it was published", dir_,
                       k == Kind::Link ? "a symbolic link" : "something that is not a folder");
    return false;
  }
  if (const std::string f = folder_in_the_way(); !f.empty()) {
    *why = folder_in_the_way_text(f) + "; nothing of this run was published";
    return false;
  }
  if (!force_)
    for (const auto& f : family_)
      if (std::find(in_place_.begin(), in_place_.end(), f) == in_place_.end() && exists_no_follow(path(f))) {
        *why = fmt::format("'{}' appeared while this run ran (another run writing there?); nothing of this run was "
                           "published; pass --force to replace it",
                           path(f));
        return false;
      }
  chmod(stage_.c_str(), default_mode(0777));
  std::error_code ec;
  if (!inside_ && k == Kind::Absent) {
    if (rename_no_replace(stage_, dir_) != 0) {
      *why = fmt::format("cannot publish into '{}': {}", dir_, error_text());
      return false;
    }
    published_ = true;
    unregister_temporary(registration_);
    return true;
  }
  // The folder exists: swap it whole when nothing in it is the user's.
  bool only_family = !inside_ && !same_file(dir_, ".");
  if (only_family)
    for (const auto& e : fs::directory_iterator(dir_, ec)) {
      const std::string n = e.path().filename().string();
      if (std::find(family_.begin(), family_.end(), n) == family_.end()) only_family = false;
    }
  if (only_family && !ec) {
    bool swapped = renameat2(AT_FDCWD, stage_.c_str(), AT_FDCWD, dir_.c_str(), RENAME_EXCHANGE) == 0;
    if (!swapped && (errno == EINVAL || errno == ENOSYS)) {
      // No exchange on this file system: for a moment there is no folder, never a mixed one.
      const std::string old = stage_ + ".old";
      swapped = rename(dir_.c_str(), old.c_str()) == 0;
      if (swapped && rename(stage_.c_str(), dir_.c_str()) != 0) {
        *why = fmt::format("cannot publish into '{}': {}; the previous results are in '{}'", dir_, error_text(), old);
        return false;
      }
      if (swapped) fs::rename(old, stage_, ec);
    }
    if (!swapped) {
      *why = fmt::format("cannot publish into '{}': {}", dir_, error_text());
      return false;
    }
    published_ = true;
    fs::remove_all(stage_, ec);  // the previous set (links in it are removed, not followed)
    unregister_temporary(registration_);
    return true;
  }
  // The user's things beside the set: the old manifest goes first (the old set
  // is no longer whole), then file by file, the old set's leftovers, and the
  // new manifest last (the new set is whole).
  if (unlink(path(manifest_).c_str()) != 0 && errno != ENOENT) {
    *why = fmt::format("cannot publish into '{}': cannot remove the old '{}': {}", dir_, path(manifest_), error_text());
    return false;
  }
  for (const auto& f : staged_)
    if (rename((fs::path(stage_) / f).c_str(), path(f).c_str()) != 0) {
      *why = fmt::format("cannot publish '{}': {}; the folder holds part of this run's files and no '{}', so no "
                         "reader takes them for a whole set",
                         path(f), error_text(), manifest_);
      return false;
    }
  for (const auto& f : family_)
    if (f != manifest_ && std::find(staged_.begin(), staged_.end(), f) == staged_.end() && exists_no_follow(path(f)) &&
        !fs::remove(path(f), ec)) {
      *why = fmt::format("cannot remove '{}' of the previous set: {}; the folder holds this run's files but no '{}', "
                         "so no reader takes them for a whole set",
                         path(f), ec.message(), manifest_);
      return false;
    }
  if (rename(staging_path(manifest_).c_str(), path(manifest_).c_str()) != 0) {
    *why = fmt::format("cannot publish '{}': {}; the folder holds this run's files but no manifest, so no reader takes "
                       "them for a whole set",
                       path(manifest_), error_text());
    return false;
  }
  published_ = true;
  rmdir(stage_.c_str());
  unregister_temporary(registration_);
  return true;
}

std::unique_ptr<TemporaryFolder> TemporaryFolder::make(const std::string& prefix, std::string* why) {
  std::error_code ec;
  std::string tmpl = (fs::temp_directory_path(ec) / (prefix + "-XXXXXX")).string();
  const HoldStops hold;  // until it is registered for removal on a stop
  if (ec || !mkdtemp(tmpl.data())) {
    *why = fmt::format("cannot create a temporary folder: {}", ec ? ec.message() : error_text());
    return nullptr;
  }
  std::unique_ptr<TemporaryFolder> t(new TemporaryFolder);
  t->path_ = tmpl;
  t->registration_ = register_temporary(tmpl, true);
  return t;
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ec;
  fs::remove_all(path_, ec);
  unregister_temporary(registration_);
}

bool write_output_set(const std::string& dir, const std::string& manifest, const OutputFiles& files, bool force,
                      std::string* why) {
  std::vector<std::string> names;
  for (const auto& f : files) names.push_back(f.first);
  auto set = OutputSet::open(dir, {manifest, names}, force, why);
  if (!set) return false;
  for (const auto& [name, content] : files)
    if (!set->add(name, content, why)) return false;
  return set->publish(why);
}

bool write_into_set(const ManifestRead& m, const std::string& member, const std::string& name,
                    std::string_view content, bool replace, std::string* why) {
  const fs::path dir = fs::path(m.path).parent_path().empty() ? fs::path(".") : fs::path(m.path).parent_path();
  const ManifestEntry* was = m.find(member);
  if (!was || !m.error.empty()) {
    *why = fmt::format("'{}' does not list '{}'", m.path, member);
    return false;
  }
  const HoldStops hold;
  FolderLock lock(dir.has_parent_path() ? dir.parent_path().string() : ".");
  ManifestRead now = read_manifest(m.path);
  const ManifestEntry* is = now.find(member);
  if (!now.error.empty() || !is || is->sha256 != was->sha256) {
    *why = fmt::format("another run published into '{}' while this one read '{}'; nothing written", dir.string(),
                       member);
    return false;
  }
  if (!write_file_atomic((dir / name).string(), content, why, replace)) return false;
  auto& entries = now.entries;
  entries.erase(std::remove_if(entries.begin(), entries.end(), [&](const auto& e) { return e.name == name; }),
                entries.end());
  entries.push_back({name, sha256_hex(content)});
  return write_file_atomic(m.path, manifest_text(entries), why, true);
}

bool write_file_atomic(const std::string& path, std::string_view content, std::string* why, bool replace) {
  const Kind k = kind_of(path);
  if (k == Kind::Folder) {
    *why = fmt::format("cannot write '{}': it is a folder", path);
    return false;
  }
  if (!replace && k != Kind::Absent) {
    *why = fmt::format("'{}' already exists; pass --force to overwrite it", path);
    return false;
  }
  const fs::path p(path);
  std::string tmp = (p.parent_path() / ("." + p.filename().string() + ".fbchart-XXXXXX")).string();
  int fd = -1, reg = -1;
  {
    const HoldStops hold;  // until the file is registered for removal on a stop
    fd = mkstemp(tmp.data());  // O_EXCL: a link planted under this name is never followed
    if (fd >= 0) reg = register_temporary(tmp, false);
  }
  if (fd < 0) {
    *why = fmt::format("cannot write '{}': {}", path, error_text());
    return false;
  }
  fchmod(fd, default_mode(0666));
  bool ok = write_all(fd, content, path, why);
  if (ok) {
    const HoldStops hold;
    // rename replaces a link at `path` itself, never the file it points to.
    ok = (replace ? rename(tmp.c_str(), path.c_str()) : rename_no_replace(tmp, path)) == 0;
    if (!ok)
      *why = errno == EEXIST ? fmt::format("'{}' appeared while this ran; pass --force to overwrite it", path)
                             : fmt::format("cannot write '{}': {}", path, error_text());
    if (!ok) unlink(tmp.c_str());
    unregister_temporary(reg);
    return ok;
  }
  unlink(tmp.c_str());
  unregister_temporary(reg);
  return false;
}

// ---- Journal ------------------------------------------------------------------

namespace {

// An exclusive lock on an open file, or why not.
bool lock_journal(int fd, const std::string& path, std::string* why) {
  while (flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EINTR) continue;
    *why = errno == EWOULDBLOCK
               ? fmt::format("'{}' is being written by another command now (a sweep into the same folder?)", path)
               : fmt::format("cannot lock '{}': {}", path, error_text());
    return false;
  }
  return true;
}

}  // namespace

std::unique_ptr<Journal> Journal::start(const std::string& path, std::string_view head, bool replace,
                                        std::string* why) {
  const fs::path dir = fs::path(path).parent_path();
  std::error_code ec;
  if (!dir.empty() && kind_of(dir.string()) == Kind::Absent) fs::create_directories(dir, ec);
  if (ec) {
    *why = fmt::format("cannot create output folder '{}': {}", dir.string(), ec.message());
    return nullptr;
  }
  std::unique_ptr<Journal> j(new Journal);
  j->path_ = path;
  j->fd_ = create_new(path, O_WRONLY | O_APPEND);
  if (j->fd_ < 0 && errno == EEXIST && replace) {
    // Replaced only when no command holds it: its lock is taken first, then it is removed.
    const int old = open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (old >= 0 && !lock_journal(old, path, why)) {
      close(old);
      return nullptr;
    }
    unlink(path.c_str());
    if (old >= 0) close(old);
    j->fd_ = create_new(path, O_WRONLY | O_APPEND);
  }
  if (j->fd_ < 0) {
    *why = errno == EEXIST ? fmt::format("'{}' already exists", path)
                           : fmt::format("cannot write '{}': {}", path, error_text());
    return nullptr;
  }
  if (!lock_journal(j->fd_, path, why)) return nullptr;  // another command created it in the same instant
  if (!j->append(head, why)) return nullptr;
  return j;
}

std::unique_ptr<Journal> Journal::resume(const std::string& path, std::string* text, std::string* why) {
  std::unique_ptr<Journal> j(new Journal);
  j->path_ = path;
  j->fd_ = open(path.c_str(), O_RDWR | O_APPEND | O_NOFOLLOW | O_CLOEXEC);
  if (j->fd_ < 0) {
    *why = errno == ELOOP ? fmt::format("'{}' is a symbolic link; fbchart does not write through links", path)
                          : fmt::format("cannot open '{}': {}", path, error_text());
    return nullptr;
  }
  struct stat st;
  if (fstat(j->fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    *why = fmt::format("'{}' is not a file", path);
    return nullptr;
  }
  if (!lock_journal(j->fd_, path, why)) return nullptr;
  text->clear();
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = pread(j->fd_, buf, sizeof buf, static_cast<off_t>(text->size()));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      *why = fmt::format("cannot read '{}': {}", path, error_text());
      return nullptr;
    }
    if (n == 0) break;
    text->append(buf, static_cast<std::size_t>(n));
  }
  // A stop within a write leaves part of a line: it is cut off, and the next append starts a whole one.
  const std::size_t keep = text->rfind('\n') == std::string::npos ? 0 : text->rfind('\n') + 1;
  if (keep < text->size()) {
    if (ftruncate(j->fd_, static_cast<off_t>(keep)) != 0) {
      *why = fmt::format("cannot write '{}': {}", path, error_text());
      return nullptr;
    }
    text->resize(keep);
  }
  return j;
}

Journal::~Journal() {
  if (fd_ >= 0) close(fd_);
}

bool Journal::append(std::string_view lines, std::string* why) { return write_whole(fd_, lines, path_, why); }

}  // namespace fbc
