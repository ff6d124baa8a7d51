// The one live progress line of the long-running subcommands (energy,
// integrators, spectrum, crosscheck --suite, bench, optimize, landscape,
// compare-optimizers, sweep): "<what> k/N  <extra>  X/s  ETA Y s" on stderr.
// The rule, the same for every command: shown only when stderr is a terminal,
// and never with --quiet (`enabled` false); it redraws one line in place, at
// most 10 times a second, and ends it with one newline. A log file gets none.
// A failed write to stderr is ignored. Not thread-safe: call it under a lock.
#pragma once
#include <chrono>
#include <string>

namespace whip::cli {

class ProgressLine {
 public:
  ProgressLine(std::string what, long total, bool enabled);
  void update(long done, const std::string& extra = {});
  // Ends the line (one newline) if it is drawn.
  void finish();
  // Erases the drawn line, before other output on the terminal; the next update() redraws it.
  void clear();

 private:
  using Clock = std::chrono::steady_clock;
  std::string what_;
  long total_;
  bool enabled_;
  bool open_line_ = false;
  Clock::time_point start_ = Clock::now(), last_draw_{};
};

}  // namespace whip::cli
