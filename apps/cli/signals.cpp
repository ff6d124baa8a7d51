#include "apps/cli/signals.hpp"

#include <unistd.h>

#include <csignal>

#include "core/io/interrupt.hpp"
#include "core/io/output_file.hpp"

namespace whip::cli {
namespace {

extern "C" void on_interrupt(int signal) {
  if (!whip::interrupt_polled() || whip::interrupt_requested()) {
    whip::remove_output_temporaries();  // no NAME.part-PID left behind
    _exit(128 + signal);
  }
  whip::request_interrupt(signal);
}

}  // namespace

void install_signal_handlers() {
  std::signal(SIGXFSZ, SIG_IGN);
  struct sigaction action = {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

}  // namespace whip::cli
