// The exit codes of the `whip` command: the one table (also in docs/cli.md and
// `whip --help`). apps/cli/main.cpp maps the library's errors (core/error.hpp) to
// them in one place.
#pragma once

namespace whip::cli {

enum ExitCode : int {
  exit_ok = 0,
  exit_internal = 1,    // internal error (a bug: please report it)
  exit_bad_input = 2,   // bad input, including an output path that cannot be created when the run starts
  exit_numerical = 3,   // numerical failure: singular state, divergence, solver failure
  exit_io = 4,          // I/O failure during the run: a write or close error (full disk), a plot script that failed
  exit_not_met = 5,     // a check ran and its verdict is "NOT met" (crosscheck --suite, crosscheck --task)
  exit_interrupted = 130,  // SIGINT (128 + 2): a long run stopped cleanly (logs flushed, partial best.json)
  exit_terminated = 143,   // SIGTERM (128 + 15): the same
};

inline constexpr const char* exit_code_table =
    "Exit codes: 0 success; 1 internal error (a bug); 2 bad input (option, value, list, model file, or an output "
    "path that cannot be created); 3 numerical failure (singular state, divergence, solver failure); 4 I/O failure "
    "during the run (write or close error, failed plot script); 5 a check ran and its verdict is NOT met; 130 / 143 interrupted by SIGINT / SIGTERM (optimize, landscape and sweep "
    "stop cleanly: logs flushed, a partial best.json; a second signal exits at once).";

}  // namespace whip::cli
