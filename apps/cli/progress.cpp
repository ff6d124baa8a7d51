#include "apps/cli/progress.hpp"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace whip::cli {

ProgressLine::ProgressLine(std::string what, long total, bool enabled, long every)
    : what_(std::move(what)), total_(total), every_(every > 0 ? every : 1), enabled_(enabled),
      tty_(isatty(fileno(stderr)) != 0) {}

void ProgressLine::update(long done, const std::string& extra) {
  if (!enabled_) return;
  const auto now = Clock::now();
  const bool last = done >= total_;
  if (tty_) {
    if (!last && now - last_draw_ < std::chrono::milliseconds(100)) return;  // redraw at most 10 times a second
  } else if (!last && done % every_ != 0) {
    return;
  }
  last_draw_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double rate = wall > 0 ? static_cast<double>(done) / wall : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
  const std::string line = fmt::format("{} {}/{}{}{}  {:.1f}/s  ETA {:.0f} s", what_, done, total_,
                                       extra.empty() ? "" : "  ", extra, rate, eta);
  if (tty_) {
    fmt::print(stderr, "\r{}   ", line);
    open_line_ = true;
    if (last) {
      fmt::print(stderr, "\n");
      open_line_ = false;
    }
  } else {
    fmt::print(stderr, "{}\n", line);
  }
  std::fflush(stderr);
}

void ProgressLine::finish() {
  if (enabled_ && tty_ && open_line_) fmt::print(stderr, "\n");
  open_line_ = false;
}

}  // namespace whip::cli
