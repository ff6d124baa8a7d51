#include "apps/cli/progress.hpp"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace whip::cli {
namespace {

// std::fputs, not fmt::print: a progress line that cannot be written is dropped, never an error.
void say(const std::string& text) {
  std::fputs(text.c_str(), stderr);
  std::fflush(stderr);
}

}  // namespace

ProgressLine::ProgressLine(std::string what, long total, bool enabled)
    : what_(std::move(what)), total_(total), enabled_(enabled && isatty(fileno(stderr)) != 0) {}

void ProgressLine::update(long done, const std::string& extra) {
  if (!enabled_) return;
  const auto now = Clock::now();
  const bool last = done >= total_;
  if (!last && now - last_draw_ < std::chrono::milliseconds(100)) return;  // redraw at most 10 times a second
  last_draw_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  // A rate and an ETA only from a measured one: at least 1 s and 5 points.
  const double rate = static_cast<double>(done) / wall;
  const std::string speed =
      wall >= 1.0 && done >= 5
          ? fmt::format("  {:.1f}/s  ETA {:.0f} s", rate, static_cast<double>(total_ - done) / rate)
          : std::string();
  say(fmt::format("\r{} {}/{}{}{}{}   {}", what_, done, total_, extra.empty() ? "" : "  ", extra, speed,
                  last ? "\n" : ""));
  open_line_ = !last;
}

void ProgressLine::clear() {
  if (open_line_) say("\r\033[K");
  open_line_ = false;
  last_draw_ = {};
}

void ProgressLine::finish() {
  if (open_line_) say("\n");
  open_line_ = false;
}

}  // namespace whip::cli
