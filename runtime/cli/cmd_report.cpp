// fbchart report: the figures docs/ quotes, written by the commands that make
// them. Experiments: each run as `fbchart run` runs it, its summary tabulated.
// Docs: every region marked with the fbchart command that writes it is
// rewritten (or, with --check, compared) with what that command prints now.
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "engine/loader.hpp"
#include "engine/text.hpp"
#include "runtime/io/input_file.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/cli/run_self.hpp"
#include "runtime/io/output.hpp"

namespace fbc {

namespace {

namespace fs = std::filesystem;

// The experiment charts among `paths`: files as given, folders' *.xml files (not their sub-folders), by name.
std::vector<std::string> experiment_files(const std::vector<std::string>& paths, std::ostream& err, bool* ok) {
  std::vector<std::string> files;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> in;
      for (const auto& e : fs::directory_iterator(p, ec))
        if (e.path().extension() == ".xml" && e.is_regular_file()) in.push_back(e.path().generic_string());
      std::sort(in.begin(), in.end());
      files.insert(files.end(), in.begin(), in.end());
    } else if (fs::is_regular_file(p, ec)) {
      files.push_back(p);
    } else {
      err << fmt::format("error: {}: no such file or folder\n", p);
      *ok = false;
    }
  }
  std::vector<std::string> experiments;
  for (const auto& f : files) {
    Diagnostics d;
    const auto doc = load_chart_file(f, d);
    if (!doc) {
      for (const auto& x : d.all()) err << x.str() << '\n';
      *ok = false;
    } else if (doc->experiment) {
      experiments.push_back(f);
    }
  }
  return experiments;
}

struct Figure {
  std::string name, unit;
  double value = 0;
};

// summary.csv: '#' lines, the header "figure,value,unit,meaning", a figure a line.
std::optional<std::vector<Figure>> read_summary(const std::string& path) {
  std::string ignored;  // a summary that cannot be read is reported by the caller as missing
  const auto text = read_input_file(path, kMaxPageBytes, "summary", &ignored);
  if (!text) return std::nullopt;
  std::vector<Figure> figs;
  bool header = true;
  for (std::size_t at = 0; at < text->size();) {
    const std::size_t end = std::min(text->find('\n', at), text->size());
    const std::string line = text->substr(at, end - at);
    at = end + 1;
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    const auto c1 = line.find(','), c2 = line.find(',', c1 + 1), c3 = line.find(',', c2 + 1);
    if (c1 == std::string::npos || c2 == std::string::npos) return std::nullopt;
    Figure f{line.substr(0, c1), line.substr(c2 + 1, c3 == std::string::npos ? std::string::npos : c3 - c2 - 1)};
    try {
      f.value = std::stod(line.substr(c1 + 1, c2 - c1 - 1));
    } catch (const std::exception&) {
      return std::nullopt;
    }
    figs.push_back(std::move(f));
  }
  return figs;
}

struct ReportArgs {
  std::vector<std::string> paths;
  bool markdown = false;
  std::vector<std::string> docs;
  bool check = false;
};

// One row per figure, one column per experiment: the figures differ between experiments, the rows stay short.
int experiments_report(const ReportArgs& a, std::ostream& out, std::ostream& err) {
  bool ok = true;
  const auto files = experiment_files(a.paths, err, &ok);
  if (!ok) return kExitInvalid;
  if (files.empty()) {
    err << "error: no experiment charts (charts with an <experiment> element) among the paths given\n";
    return kExitInvalid;
  }
  std::vector<std::string> names, columns;
  std::map<std::string, std::string> units;
  std::map<std::pair<std::string, std::string>, double> value;  // (figure, experiment)
  // Each run in a folder of its own in a private temporary folder (random name, mode 0700).
  std::string why;
  const auto tmp = TemporaryFolder::make("fbchart-report", &why);
  if (!tmp) {
    err << "error: " << why << '\n';
    return kExitFailure;
  }
  for (std::size_t k = 0; k < files.size(); ++k) {
    const std::string& f = files[k];
    const std::string col = fs::path(f).stem().string(), dir = (fs::path(tmp->path()) / std::to_string(k)).string();
    if (std::find(columns.begin(), columns.end(), col) != columns.end()) {
      err << fmt::format("error: {}: a second experiment named '{}'; a column names its experiment by its file name: "
                         "rename one of them\n",
                         f, col);
      return kExitInvalid;
    }
    const SelfRun r = run_self({"run", f, "--out", dir, "--force"});
    const auto figs = read_summary(dir + "/summary.csv");
    if (r.exit_code != 0 || !figs) {
      err << fmt::format("error: {}: the run failed (exit code {}); its figures are not tabulated\n", f, r.exit_code);
      ok = false;
      continue;
    }
    columns.push_back(col);
    for (const auto& x : *figs) {
      if (!units.count(x.name)) names.push_back(x.name);
      units[x.name] = x.unit;
      value[{x.name, col}] = x.value;
    }
  }
  if (!ok) return kExitFailure;
  const auto cell = [&](const std::string& n, const std::string& c) {
    const auto it = value.find({n, c});
    return it == value.end() ? std::string() : fmt::format("{:.4g}", it->second);
  };
  if (a.markdown) {
    out << "| figure | unit |";
    for (const auto& c : columns) out << ' ' << c << " |";
    out << "\n|---|---|";
    for (std::size_t k = 0; k < columns.size(); ++k) out << "---:|";
    out << '\n';
  } else {
    out << fmt::format("{:<24} {:<6}", "figure", "unit");
    for (const auto& c : columns) out << fmt::format(" {:>10}", c);
    out << '\n';
  }
  for (const auto& n : names) {
    if (a.markdown) {
      out << "| " << n << " | " << units[n] << " |";
      for (const auto& c : columns) out << ' ' << cell(n, c) << " |";
    } else {
      out << fmt::format("{:<24} {:<6}", n, units[n]);
      for (const auto& c : columns) out << fmt::format(" {:>10}", cell(n, c));
    }
    out << '\n';
  }
  return kExitOk;
}

// A region of a docs file:
//   <!-- fbchart ARGS -->          the command that writes it
//   ...                            what it printed
//   <!-- end of fbchart output -->
// ARGS with --markdown are written as they print; other output goes into a
// fenced block that starts with the command line. A non-zero exit code is
// shown after the output.
constexpr std::string_view kOpen = "<!-- fbchart ", kOpenEnd = " -->", kClose = "<!-- end of fbchart output -->";

std::string region_body(const std::string& args_text, const std::string& folder, std::string* why) {
  std::vector<std::string> args;
  for (std::size_t at = 0; at < args_text.size();) {
    const std::size_t sp = std::min(args_text.find(' ', at), args_text.size());
    if (sp > at) args.push_back(args_text.substr(at, sp - at));
    at = sp + 1;
  }
  const SelfRun r = run_self(args, folder);
  if (r.exit_code < 0) {
    *why = r.out;
    return {};
  }
  const bool raw = std::find(args.begin(), args.end(), "--markdown") != args.end();
  std::string body = raw ? r.out : "```\n$ fbchart " + args_text + "\n" + r.out;
  if (!body.empty() && body.back() != '\n') body += '\n';
  if (r.exit_code != 0) body += raw ? fmt::format("\n(exit code {})\n", r.exit_code) : fmt::format("(exit code {})\n", r.exit_code);
  if (!raw) body += "```\n";
  return body;
}

// The text with every region rewritten; nullopt with why on a malformed region.
std::optional<std::string> regenerate(const std::string& path, const std::string& text, const std::string& folder,
                                      std::size_t* regions, std::string* why) {
  std::string out;
  std::size_t at = 0;
  int line = 1;
  const auto line_of = [&](std::size_t pos) {
    return line + static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(at),
                                              text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
  };
  for (;;) {
    const std::size_t open = text.find(kOpen, at);
    if (open == std::string::npos) break;
    const std::size_t open_end = text.find(kOpenEnd, open);
    const std::size_t eol = text.find('\n', open);
    if (open_end == std::string::npos || eol == std::string::npos || open_end > eol) {
      *why = fmt::format("{}:{}: '{}' without '{}' on the same line", path, line_of(open), kOpen, kOpenEnd);
      return std::nullopt;
    }
    const std::size_t close = text.find(kClose, eol);
    const std::size_t next_open = text.find(kOpen, eol);
    if (close == std::string::npos || (next_open != std::string::npos && next_open < close)) {
      *why = fmt::format("{}:{}: a generated region without its closing '{}'", path, line_of(open), kClose);
      return std::nullopt;
    }
    const std::string args = text.substr(open + kOpen.size(), open_end - open - kOpen.size());
    const std::string body = region_body(args, folder, why);
    if (!why->empty()) {
      *why = fmt::format("{}:{}: fbchart {}: {}", path, line_of(open), args, *why);
      return std::nullopt;
    }
    out.append(text, at, eol + 1 - at);
    out += body;
    line = line_of(close);
    at = close;
    ++*regions;
  }
  out.append(text, at);
  return out;
}

// Where --check runs the regions' commands: a scratch folder that shows every entry of the current
// one through a link, but for `out`, so that the outputs they write (out/fig08 ...) land there and
// the user's are left as they are. Removed with what it holds (not what the links point to).
class CheckFolder {
 public:
  explicit CheckFolder(std::string* why) {
    std::error_code ec;
    std::string tmpl = (std::filesystem::temp_directory_path(ec) / "fbchart-check-XXXXXX").string();
    if (ec || !mkdtemp(tmpl.data())) {
      *why = fmt::format("cannot make a scratch folder in {}: {}", tmpl, std::strerror(errno));
      return;
    }
    path_ = tmpl;
    const auto here = std::filesystem::current_path(ec);
    for (const auto& e : std::filesystem::directory_iterator(here, ec)) {
      if (e.path().filename() == "out") continue;
      std::filesystem::create_symlink(e.path(), std::filesystem::path(path_) / e.path().filename(), ec);
      if (ec) {
        *why = fmt::format("cannot link {} into {}: {}", e.path().string(), path_, ec.message());
        return;
      }
    }
    if (ec) *why = fmt::format("cannot list {}: {}", here.string(), ec.message());
  }
  ~CheckFolder() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  CheckFolder(const CheckFolder&) = delete;
  CheckFolder& operator=(const CheckFolder&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

int docs_report(const ReportArgs& a, std::ostream& out, std::ostream& err) {
  int rc = kExitOk;
  std::string scratch_why;
  std::optional<CheckFolder> scratch;
  if (a.check) {
    scratch.emplace(&scratch_why);
    if (!scratch_why.empty()) {
      err << "error: " << scratch_why << '\n';
      return kExitFailure;
    }
  }
  for (const auto& path : a.docs) {
    std::string read_why;
    const auto text = read_input_file(path, kMaxPageBytes, "documentation page", &read_why);
    if (!text) {
      err << fmt::format("error: {}\n", read_why);
      return kExitFailure;
    }
    std::string why;
    std::size_t regions = 0;
    const auto fresh = regenerate(path, *text, scratch ? scratch->path() : std::string(), &regions, &why);
    if (!fresh) {
      err << "error: " << why << '\n';
      return kExitInvalid;
    }
    if (*fresh == *text) {
      out << fmt::format("{}: {} region(s), up to date\n", path, regions);
    } else if (a.check) {
      err << fmt::format("error: {}: stale: what its fbchart commands print now differs; run fbchart report --docs {}\n",
                         path, path);
      rc = kExitFailure;
    } else if (!write_file_atomic(path, *fresh, &why)) {
      err << "error: " << why << '\n';
      return kExitFailure;
    } else {
      out << fmt::format("{}: {} region(s), rewritten\n", path, regions);
    }
  }
  return rc;
}

const CommandRegistration reg{
    {"report", "the figures docs quote: experiments' summaries as a table, or docs regions rewritten by their commands",
     65, [](Options& cmd) {
       auto a = std::make_shared<ReportArgs>();
       cmd.add_option("paths", a->paths, "experiment charts, or folders of them (e.g. charts/experiments)");
       cmd.add_flag("--markdown", a->markdown, "the experiments' table as Markdown");
       cmd.add_option("--docs", a->docs,
                      "Markdown files whose '<!-- fbchart ARGS -->' regions are rewritten with what fbchart ARGS "
                      "prints now")
           .type_name("FILE ...");
       cmd.add_flag("--check", a->check,
                    "with --docs: rewrite nothing (the regions' commands run in a scratch folder, so their outputs "
                    "leave out/ as it is); exit 1 when a file is stale");
       return [a] {
         if (!a->docs.empty() == !a->paths.empty()) {
           std::cerr << "error: report: give experiment charts (or folders), or --docs FILE..., not both\n";
           return kExitInvalid;
         }
         return a->docs.empty() ? experiments_report(*a, std::cout, std::cerr) : docs_report(*a, std::cout, std::cerr);
       };
     }}};

}  // namespace
}  // namespace fbc
