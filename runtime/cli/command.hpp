// runtime/cli: the command line. One file per command (cmd_*.cpp), the command
// registry, the arguments and output options commands share, and main. May use
// runtime/sim, runtime/port, runtime/io and engine/; nothing below includes it.
//
// fbchart's commands register themselves, as block types do: a new command is
// a new file, and main.cpp stays as it is.
#pragma once

#include <functional>
#include <string_view>
#include <vector>

#include "runtime/cli/options.hpp"

namespace fbc {

// Exit codes of every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // an I/O or run-time failure
inline constexpr int kExitInvalid = 2;  // an invalid chart or argument

using CommandAction = std::function<int()>;

struct Command {
  std::string_view name;
  std::string_view help;
  int order;  // position in --help
  // Declares the command's options on `cmd` (bound to storage it owns) and returns what runs it.
  std::function<CommandAction(Options& cmd)> setup;
};

struct CommandRegistration {
  explicit CommandRegistration(Command c);
};

// All commands, in --help order.
std::vector<const Command*> commands();

}  // namespace fbc
