// The program's signal handlers (SIGINT, SIGTERM, SIGXFSZ), installed once by main.
#pragma once

namespace whip::cli {

// SIGINT, SIGTERM: a run that polls (optimize, landscape, sweep) is asked to
// stop cleanly (core/io/interrupt.hpp); a second signal, or one during a run
// that does not poll, removes the temporaries of the result files being
// written (core/io/output_file.hpp) and exits at once with 128 + the signal.
// SIGXFSZ is ignored: a file-size limit (ulimit -f) makes a write fail with
// EFBIG, reported as an I/O error, instead of killing the process.
void install_signal_handlers();

}  // namespace whip::cli
