// Interrupts (issue 23): a long run (an optimisation, a landscape, a sweep)
// stops cleanly when the program asks it to. The program's signal handler
// (apps/cli) calls request_interrupt(signal), which only stores the signal in
// a volatile std::sig_atomic_t; the library polls interrupt_requested()
// between evaluations and throws Interrupted, after its logs are flushed and
// its partial results written. The library knows no signal handler and no flag.
#pragma once
#include "core/error.hpp"

namespace whip {

// Async-signal-safe: records `signal` (e.g. SIGINT = 2); the first one wins.
void request_interrupt(int signal) noexcept;
// The recorded signal, or 0 when none.
int interrupt_signal() noexcept;
inline bool interrupt_requested() noexcept { return interrupt_signal() != 0; }
// Forgets the recorded signal (tests).
void clear_interrupt() noexcept;

// While one is alive, a run polls interrupt_requested(): the program's handler
// then records a first signal instead of exiting at once (interrupt_polled()).
class InterruptPolling {
 public:
  InterruptPolling() noexcept;
  ~InterruptPolling();
  InterruptPolling(const InterruptPolling&) = delete;
  InterruptPolling& operator=(const InterruptPolling&) = delete;
};
// Async-signal-safe: whether a run is polling now.
bool interrupt_polled() noexcept;

// Thrown by a long run that stopped because of an interrupt: signal() is the
// signal recorded; the message says what was kept.
class Interrupted : public Error {
 public:
  Interrupted(const std::string& message, int signal) : Error(message), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Throws Interrupted("interrupted (signal N): `what`") when an interrupt was requested.
void throw_if_interrupted(const std::string& what);

}  // namespace whip
