#include "core/io/interrupt.hpp"

#include <csignal>
#include <string>

namespace whip {
namespace {

volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_polling = 0;  // live InterruptPolling objects (one thread creates them)

}  // namespace

void request_interrupt(int signal) noexcept {
  if (g_signal == 0) g_signal = signal;
}

int interrupt_signal() noexcept { return g_signal; }

void clear_interrupt() noexcept { g_signal = 0; }

InterruptPolling::InterruptPolling() noexcept { g_polling = g_polling + 1; }
InterruptPolling::~InterruptPolling() { g_polling = g_polling - 1; }
bool interrupt_polled() noexcept { return g_polling > 0; }

void throw_if_interrupted(const std::string& what) {
  const int s = g_signal;
  if (s != 0) throw Interrupted("interrupted (signal " + std::to_string(s) + "): " + what, s);
}

}  // namespace whip
