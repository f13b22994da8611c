// runtime/io: files in and out: safe output folders, traces and their CSV,
// tables, plots, provenance and hashes, number formats, target files, block
// docs. May use engine/ only; every other room of runtime/ may use it.
//
// Writing results safely (docs/hardening.md, "Outputs"): one command's files
// are published as one set, all or none; never over the user's files without
// --force; never through a symbolic link; temporary names are random and
// created exclusively; a stop by SIGINT, SIGTERM or SIGHUP removes them.
#pragma once

#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace fbc {

// From main, before any output is opened: on SIGINT, SIGTERM or SIGHUP the
// temporary files and folders of unpublished outputs are removed, a line says
// so on stderr, and the process ends by that signal (exit status 128 + n).
void remove_temporaries_on_stop();

// What that line says of the results after "stopped by SIGTERM", in place of
// "nothing of this run was published" (a sweep keeps its finished rows: where,
// and how to continue). Set once, before the long part of a command.
void set_stop_note(const std::string& note);

// The files of one result, by name, with their contents.
using OutputFiles = std::vector<std::pair<std::string, std::string>>;

// What one command writes into an output folder: every name it may write, and
// its manifest's name (runtime/io/manifest.hpp), which is added to the names.
struct OutputFamily {
  std::string manifest;            // "run.manifest"
  std::vector<std::string> files;  // "trace.csv", ...
};

// One command's files in one folder, staged in a private temporary folder and
// published together, the manifest last. Where the folder is new, or holds
// nothing but files of this command (its family), publishing is one rename of
// the whole folder: a reader sees the old set or the new one, never a mix.
// Where it holds other things of the user's (say `--out .`), the old manifest
// is removed, the files are renamed in one by one, and the new manifest comes
// last: a reader that checks what it read against the manifest never takes a
// mix (concurrent runs are kept apart by a lock).
class OutputSet {
 public:
  // Fails (with why) when `dir` is a file or a link, cannot be made or written,
  // or holds one of `family` and !force. Nothing is created in `dir` itself
  // before publish().
  static std::unique_ptr<OutputSet> open(const std::string& dir, const OutputFamily& family, bool force,
                                         std::string* why);
  ~OutputSet();  // unpublished: the staged files are removed
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  const std::string& dir() const { return dir_; }
  std::string path(const std::string& name) const;  // where `name` will be once published

  // Stages a file of the family. A file opened with create() is the caller's to
  // fclose (checking the result) before publish().
  bool add(const std::string& name, std::string_view content, std::string* why);
  std::FILE* create(const std::string& name, std::string* why);
  // A working file in the staging folder that is never published (removed by publish()).
  std::FILE* scratch(const std::string& name, std::string* why);
  std::string staging_path(const std::string& name) const;
  // A file of the family that this command writes in the folder itself while
  // it runs (a Journal): not taken for another run's, removed when the set is published.
  void keep_in_place(const std::string& name) { in_place_.push_back(name); }

  // Publishes the staged files with their manifest and removes the family's files not among them.
  // Under --force the last set published wins whole; without it, a set that
  // another run published meanwhile is kept and this one is refused.
  bool publish(std::string* why);

 private:
  // The first of the set's names that is a folder in the output folder, or empty.
  std::string folder_in_the_way() const;
  OutputSet() = default;
  std::FILE* open_new(const std::string& name, bool scratch, std::string* why);
  std::string dir_, stage_;
  std::string manifest_;
  std::vector<std::string> family_, staged_, scratch_, in_place_;
  bool force_ = false, inside_ = false, published_ = false;
  int registration_ = -1;
};

// A file of results that grows in its output folder while a long command runs
// (a sweep's finished rows, a line each), so that what was finished survives
// any stop, SIGKILL included: each append is whole lines in one write, and a
// torn last line (a stop within a write) is cut off when the file is resumed.
// Held under an exclusive lock while open: no second command writes it at once.
class Journal {
 public:
  // A new journal at `path` (its folder made where absent) starting with `head`;
  // an existing one is replaced only with `replace`, and never while another command holds it.
  static std::unique_ptr<Journal> start(const std::string& path, std::string_view head, bool replace,
                                        std::string* why);
  // An existing journal, to be continued: *text is what it holds, complete lines only.
  static std::unique_ptr<Journal> resume(const std::string& path, std::string* text, std::string* why);
  ~Journal();
  Journal(const Journal&) = delete;
  Journal& operator=(const Journal&) = delete;

  bool append(std::string_view lines, std::string* why);
  const std::string& path() const { return path_; }

 private:
  Journal() = default;
  int fd_ = -1;
  std::string path_;
};

// A private folder under the system's temporary folder (random name, mode
// 0700), removed with what it holds when this goes, or on a stop by signal.
class TemporaryFolder {
 public:
  static std::unique_ptr<TemporaryFolder> make(const std::string& prefix, std::string* why);
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  TemporaryFolder() = default;
  std::string path_;
  int registration_ = -1;
};

// Stages and publishes `files` as one set with its manifest (OutputSet::open, add, publish).
bool write_output_set(const std::string& dir, const std::string& manifest, const OutputFiles& files, bool force,
                      std::string* why);

struct ManifestRead;

// A file written into a published set that it belongs to (plot.svg redrawn from
// the set's trace.csv), and added to the set's manifest, both under the lock
// publishing takes: refused, nothing written, when the manifest no longer lists
// `member` as it was when `m` was read (another run published there meanwhile).
bool write_into_set(const ManifestRead& m, const std::string& member, const std::string& name,
                    std::string_view content, bool replace, std::string* why);

// One file, written beside `path` under a random name and renamed into place:
// never a truncated file, never through a link planted at `path`. Without
// `replace` an existing `path` is an error, even one that appears meanwhile.
bool write_file_atomic(const std::string& path, std::string_view content, std::string* why, bool replace = true);

}  // namespace fbc
