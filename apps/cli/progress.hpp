// A live progress line on stderr for the long-running subcommands
// (landscape, compare-optimizers): "<what> k/N  <extra>  X/s  ETA Y s".
// On a terminal it redraws one line; otherwise it prints a line every
// `every` items and at the end. Not thread-safe: call it under a lock.
#pragma once
#include <chrono>
#include <string>

namespace whip::cli {

class ProgressLine {
 public:
  ProgressLine(std::string what, long total, bool enabled, long every = 200);
  void update(long done, const std::string& extra = {});
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::string what_;
  long total_, every_;
  bool enabled_, tty_;
  bool open_line_ = false;
  Clock::time_point start_ = Clock::now(), last_draw_{};
};

}  // namespace whip::cli
