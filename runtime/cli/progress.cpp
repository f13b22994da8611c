#include "runtime/cli/progress.hpp"

#include <fmt/format.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <ostream>

namespace fbc {

std::string format_wall_time(double s) {
  if (!(s >= 0) || !std::isfinite(s)) return "?";
  if (s < 10) return fmt::format("{:.1f} s", s);
  const auto whole = static_cast<long long>(std::llround(s));
  if (whole < 60) return fmt::format("{} s", whole);
  if (whole < 3600) return fmt::format("{} min {:02} s", whole / 60, whole % 60);
  return fmt::format("{} h {:02} min", whole / 3600, whole % 3600 / 60);
}

std::string progress_text(std::size_t done, std::size_t total, std::size_t done_before, double elapsed_s,
                          const char* items) {
  std::string s = fmt::format("{}/{} {}, {} so far", done, total, items, format_wall_time(elapsed_s));
  if (done >= total) return s;
  if (done > done_before && elapsed_s > 0) {
    const double per_item = elapsed_s / static_cast<double>(done - done_before);
    s += ", about " + format_wall_time(per_item * static_cast<double>(total - done)) + " left";
  } else {
    s += ", time left not known yet";
  }
  return s;
}

Progress::Progress(std::size_t total, std::size_t done_before, const char* items, double interval_s, bool quiet,
                   std::ostream& err)
    : total_(total),
      before_(done_before),
      items_(items),
      interval_s_(interval_s),
      quiet_(quiet),
      terminal_(isatty(STDERR_FILENO) != 0),
      err_(err),
      start_(Clock::now()),
      last_(start_) {}

double Progress::elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

void Progress::update(std::size_t done) {
  if (quiet_) return;
  if (terminal_) {
    if (done == shown_) return;
    shown_ = done;
    constexpr std::size_t kWidth = 30;
    const std::size_t fill = total_ ? done * kWidth / total_ : kWidth;
    // Cleared to the end of the line: the text after the bar may get shorter.
    err_ << fmt::format("\r[{}{}] {}\x1b[K", std::string(fill, '#'), std::string(kWidth - fill, '.'),
                        progress_text(done, total_, before_, elapsed(), items_))
         << std::flush;
    return;
  }
  if (interval_s_ <= 0) return;
  const auto now = Clock::now();
  if (std::chrono::duration<double>(now - last_).count() < interval_s_) return;
  last_ = now;
  err_ << "progress: " << progress_text(done, total_, before_, elapsed(), items_) << '\n' << std::flush;
}

void Progress::finish(std::size_t done) {
  if (quiet_ || !terminal_) return;
  shown_ = static_cast<std::size_t>(-1);
  update(done);
  err_ << '\n';
}

std::size_t screen_lines() {
  winsize w{};
  if (isatty(STDOUT_FILENO) && ioctl(STDOUT_FILENO, TIOCGWINSZ, &w) == 0 && w.ws_row > 0) return w.ws_row;
  if (const char* l = std::getenv("LINES")) {
    char* end = nullptr;
    const long n = std::strtol(l, &end, 10);
    if (end != l && *end == '\0' && n > 0 && n < 100000) return static_cast<std::size_t>(n);
  }
  return 24;
}

}  // namespace fbc
