// fbchart: check, run and document DCC-style function-block charts. The
// commands register themselves (runtime/cmd_*.cpp).
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>

#include "runtime/command.hpp"
#include "runtime/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fbchart: DCC-style function-block charts, checked, compiled and simulated"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(fbc::version()));

  std::vector<std::pair<CLI::App*, fbc::CommandAction>> actions;
  for (const fbc::Command* c : fbc::commands()) {
    CLI::App* sub = app.add_subcommand(std::string(c->name), std::string(c->help));
    actions.emplace_back(sub, c->setup(*sub));
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? fbc::kExitOk : fbc::kExitInvalid;
  }
  for (auto& [sub, action] : actions)
    if (sub->parsed()) return action();
  return fbc::kExitInvalid;
}
