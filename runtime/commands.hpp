// The fbchart commands, callable from main and from tests. Each returns the
// process exit code: 0 ok, 1 an I/O or run-time failure, 2 an invalid chart or argument.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace fbc {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitInvalid = 2;

struct ChartArgs {
  std::string chart;
  std::vector<std::string> set;  // "name=value"
  bool strict = false;
  bool dataflow = false;
};

struct RunArgs {
  ChartArgs chart;
  std::string duration = "1s";
  std::vector<std::string> trace;  // signal names; comma lists allowed
  std::string sample;              // empty: the fastest runtime group's sampling time
  std::string out = "out";
  bool force = false;
};

int cmd_check(const ChartArgs& a, std::ostream& out, std::ostream& err);
int cmd_run(const RunArgs& a, std::ostream& out, std::ostream& err);
int cmd_blocks(const std::string& type, bool markdown, std::ostream& out, std::ostream& err);

}  // namespace fbc
