// How far a long command has come, on standard error: on a terminal a bar
// redrawn in place; otherwise (a batch job's log) a line every few seconds;
// both with the time left. And how much of a table fits on the screen.
#pragma once

#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <string>

namespace fbc {

// "12/40 variants, 8 s so far, about 19 s left": the time left from the pace of
// the items done by this run (`done_before` were done by an earlier one).
std::string progress_text(std::size_t done, std::size_t total, std::size_t done_before, double elapsed_s,
                          const char* items);

// A wall time as a person reads it: "0.4 s", "8 s", "3 min 20 s", "2 h 05 min".
std::string format_wall_time(double s);

class Progress {
 public:
  // `interval_s`: between lines when not on a terminal (0: none); `quiet`: nothing at all.
  Progress(std::size_t total, std::size_t done_before, const char* items, double interval_s, bool quiet,
           std::ostream& err);
  void update(std::size_t done);  // call often: draws when due
  void finish(std::size_t done);

 private:
  using Clock = std::chrono::steady_clock;
  double elapsed() const;
  std::size_t total_, before_;
  const char* items_;
  double interval_s_;
  bool quiet_, terminal_;
  std::ostream& err_;
  Clock::time_point start_, last_;
  std::size_t shown_ = static_cast<std::size_t>(-1);
};

// The lines of the terminal standard output goes to; else $LINES; else 24.
std::size_t screen_lines();

}  // namespace fbc
