// A child process for a plot script: `python path args...` with its stdout
// dropped (so a command's --json output stays one object) and its stderr
// captured, for the one error line a failure makes.
#pragma once
#include <string>
#include <vector>

namespace whip::cli {

// Runs it and waits; the exit status (-1 when it did not exit normally). Throws
// PlotError when it cannot start.
int spawn_script(const std::string& python, const std::string& path, const std::vector<std::string>& args,
                 std::string& stderr_text);

// The last non-blank line of `text` (a traceback's error), or "".
std::string last_line(const std::string& text);

}  // namespace whip::cli
