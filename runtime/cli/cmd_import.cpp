// fbchart import plcopen FILE -o chart.xml: the FBD programs of a PLCopen project as a chart,
// its function blocks as sub-chart files beside it. The chart set is checked before it is
// written; nothing is written when any part fails.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "engine/compiler.hpp"
#include "engine/text.hpp"
#include "runtime/io/input_file.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/io/output.hpp"
#include "runtime/port/plcopen.hpp"
#include "runtime/port/plcopen_iec.hpp"

namespace fbc {

namespace {

namespace fs = std::filesystem;

struct ImportArgs {
  std::string from, file, out;
  port::PlcopenImportOptions opt;
  bool force = false, mapping = false;
};

// A check error in a written file, said at the PLCopen element that line came from.
SourceLoc origin_of(const port::PlcopenImport& r, const std::vector<std::string>& written, const SourceLoc& at) {
  for (std::size_t f = 0; f < written.size(); ++f) {
    if (!at.file || *at.file != written[f]) continue;
    SourceLoc best{};
    for (const auto& o : r.origins[f])
      if (o.line <= at.line) best = o.from;
    return best;
  }
  return at;
}

int import_chart(const ImportArgs& a, std::ostream& out, std::ostream& err) {
  if (a.mapping) {
    out << port::iec::mapping_markdown();
    return kExitOk;
  }
  if (a.from != "plcopen") {
    err << fmt::format("error: import {}: only 'plcopen' is known (fbchart import plcopen FILE -o chart.xml)\n", a.from);
    return kExitInvalid;
  }
  if (a.file.empty()) {
    err << "error: import plcopen: the PLCopen file is required\n";
    return kExitInvalid;
  }
  std::string read_why;
  const auto text = read_input_file(a.file, kMaxProjectBytes, "PLCopen project", &read_why);
  if (!text) {
    err << fmt::format("error: {}\n", read_why);
    return kExitInvalid;
  }
  port::PlcopenImportOptions opt = a.opt;
  if (!a.out.empty()) opt.chart_file = fs::path(a.out).filename().string();
  Diagnostics d;
  const port::PlcopenImport r = port::plcopen_import(*text, a.file, opt, d);
  if (!r.files.empty()) {
    // The chart set must check as written, or the import is wrong: check it in a private folder first.
    std::string why;
    const auto tmp = TemporaryFolder::make("fbchart-import", &why);
    if (!tmp) {
      err << fmt::format("error: {}, to check the import in\n", why);
      return kExitFailure;
    }
    std::vector<std::string> written;
    for (const auto& [name, content] : r.files) {
      written.push_back((fs::path(tmp->path()) / name).string());
      if (!write_file_atomic(written.back(), content, &why)) {
        err << fmt::format("error: {}\n", why);
        return kExitFailure;
      }
    }
    Diagnostics check;
    compile_file(written[0], CompileOptions{}, check);
    for (const auto& x : check.all()) {
      if (x.severity == Severity::Note) continue;
      const SourceLoc at = origin_of(r, written, x.loc);
      if (x.severity == Severity::Error)
        d.error(at, fmt::format("the imported chart does not check, an importer fault to report: {}", x.message));
      else
        d.warning(at, fmt::format("the imported chart: {}", x.message));
    }
  }
  for (const auto& x : d.all()) err << x.str() << '\n';
  if (r.files.empty() || d.has_errors()) {
    err << fmt::format("{}: {} error(s), {} warning(s); nothing written\n", a.file, d.error_count(), d.warning_count());
    return kExitInvalid;
  }
  if (a.out.empty()) {
    if (r.files.size() > 1) {
      err << fmt::format("error: the project has {} function block(s) that become sub-chart files: give -o chart.xml\n",
                         r.files.size() - 1);
      return kExitInvalid;
    }
    out << r.files[0].second;
    return kExitOk;
  }
  const fs::path dir = fs::path(a.out).parent_path().empty() ? fs::path(".") : fs::path(a.out).parent_path();
  std::string why;
  // The set's manifest is named after its chart: two charts imported into one folder keep theirs apart.
  // ".import.manifest": never the name of a command's manifest (an import into a run's folder as run.xml).
  const std::string manifest = fs::path(a.out).stem().string() + ".import.manifest";
  if (!write_output_set(dir.string(), manifest, r.files, a.force, &why)) {
    err << fmt::format("error: {}\n", why);
    return kExitFailure;
  }
  for (const auto& f : r.files) err << fmt::format("wrote {}\n", (dir / f.first).string());
  err << fmt::format("wrote {} (the set's manifest, docs/hardening.md)\n", (dir / manifest).string());
  return kExitOk;
}

const CommandRegistration reg{
    {"import", "read the FBD programs of a PLCopen XML file (Beremiz, OpenPLC, CODESYS, fbchart) into a chart", 71,
     [](Options& cmd) {
       auto a = std::make_shared<ImportArgs>();
       cmd.add_option("format", a->from, "plcopen");
       cmd.add_option("file", a->file, "the PLCopen file to read (TC6 XML 2.01, or CODESYS's 2.00)");
       cmd.add_option("-o,--out,--output", a->out,
                      "chart file to write; function blocks become sub-chart files beside it (default: standard output)");
       cmd.add_option("--program", a->opt.program, "import this program only (needed when no task names one)");
       cmd.add_option("--sampling", a->opt.sampling, "cycle time of a program no task runs (default 10ms)");
       cmd.add_flag("--partial", a->opt.partial, "import what can be mapped, each skipped item a warning");
       cmd.add_option("--order", a->opt.order,
                      "run sequence of blocks without executionOrderId: auto (the writing tool's rule), file "
                      "(Beremiz since 2022-10-28, OpenPLC Editor), sheet (Beremiz before)")
           .one_of({"auto", "file", "sheet"})
           .capture_default_str();
       cmd.add_flag("--mapping,--markdown", a->mapping,
                    "print the IEC standard functions and the free blocks they become (a Markdown table)");
       cmd.add_flag("--force", a->force, "overwrite the output files");
       return [a] { return import_chart(*a, std::cout, std::cerr); };
     }}};

}  // namespace
}  // namespace fbc
