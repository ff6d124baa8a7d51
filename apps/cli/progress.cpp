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
  const double rate = wall > 0 ? static_cast<double>(done) / wall : 0.0;
  const std::string eta = rate > 0 ? fmt::format("ETA {:.0f} s", static_cast<double>(total_ - done) / rate) : "ETA ?";
  say(fmt::format("\r{} {}/{}{}{}  {:.1f}/s  {}   {}", what_, done, total_, extra.empty() ? "" : "  ", extra, rate, eta,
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
