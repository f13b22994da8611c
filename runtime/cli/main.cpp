// fbchart: check, run and document DCC-style function-block charts. The
// commands register themselves (runtime/cmd_*.cpp).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <iostream>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include "engine/text.hpp"
#include "runtime/cli/command.hpp"
#include "runtime/cli/memory_policy.hpp"
#include "runtime/io/output.hpp"
#include "runtime/io/version.hpp"

int main(int argc, char** argv) {
  fbc::rerun_with_huge_pages(argv);
  fbc::keep_freed_memory();
  fbc::remove_temporaries_on_stop();
  CLI::App app{"fbchart: DCC-style function-block charts, checked, compiled and simulated"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(fbc::version()));

  std::vector<std::pair<CLI::App*, fbc::CommandAction>> actions;
  for (const fbc::Command* c : fbc::commands()) {
    CLI::App* sub = app.add_subcommand(std::string(c->name), std::string(c->help));
    actions.emplace_back(sub, c->setup(*sub));
  }
  // An unknown command is named, with the nearest one (CLI11 would only say a subcommand is required).
  if (argc >= 2 && argv[1][0] != '-') {
    const std::string_view word = argv[1];
    std::vector<std::string_view> names;
    for (const fbc::Command* c : fbc::commands()) names.push_back(c->name);
    if (std::find(names.begin(), names.end(), word) == names.end()) {
      const std::string hint = fbc::did_you_mean(word, names);
      std::cerr << "error: '" << word << "' is not an fbchart command; " << (hint.empty() ? "" : hint + " ")
                << "Commands: " << fbc::join_quoted(names) << " (fbchart --help)\n";
      return fbc::kExitInvalid;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? fbc::kExitOk : fbc::kExitInvalid;
  }
  for (auto& [sub, action] : actions)
    if (sub->parsed()) {
      // Out of memory is reported, not an abort: what ran out and what to try.
      try {
        return action();
      } catch (const std::bad_alloc&) {
        const std::string& name = sub->get_name();
        const bool runs = name == "run" || name == "sweep" || name == "twin";
        std::cerr << "error: out of memory in 'fbchart " << name << "'; nothing was published. Try a smaller chart"
                  << (runs ? ", fewer traced signals (--trace), a sparser trace (--sample) or a shorter --duration"
                           : "")
                  << "\n";
        return fbc::kExitFailure;
      }
    }
  return fbc::kExitInvalid;
}
