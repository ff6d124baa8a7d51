// The end of every command: standard output flushed and checked.
#pragma once

namespace whip::cli {

// Standard output is checked at the end of every command, --help and --version
// included: a write or flush that fails (>/dev/full, a full disk, ulimit -f)
// is exit 4 with one line, never exit 0 with nothing or half of it written.
// Returns `code`, or exit_io when the command succeeded but its output did not.
int finish_standard_output(int code);

}  // namespace whip::cli
