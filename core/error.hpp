// The one error hierarchy of the library. Every error the library throws
// derives from whip::Error; the CLI maps the four kinds to the exit codes of
// the table of docs/cli.md in one place (apps/cli/main.cpp, apps/cli/exit_codes.hpp).
#pragma once
#include <stdexcept>
#include <string>

namespace whip {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Invalid model or input: the message names the offending value and what was expected.
class InputError : public Error {
 public:
  using Error::Error;
};

// A singular state, a divergence or a solver failure. `time` (s) and `joint`
// (a name, or empty) say where, when known; `cause` is the short reason.
class NumericalError : public Error {
 public:
  explicit NumericalError(const std::string& message, double time = -1.0, std::string joint = {},
                          std::string cause = {})
      : Error(message), time_(time), joint_(std::move(joint)), cause_(std::move(cause)) {}
  double time() const { return time_; }  // -1 when not known
  const std::string& joint() const { return joint_; }
  const std::string& cause() const { return cause_; }

 private:
  double time_;
  std::string joint_, cause_;
};

// A numerical failure as a value, for a run that reports rather than throws
// (a diverged simulation, an optimiser's failed evaluation): what
// NumericalError carries. raise() throws it.
struct NumericalFailure {
  std::string message;  // names the time and the cause
  double time = -1.0;   // -1 when not known
  std::string joint;    // empty when not known
  std::string cause;    // "singular", "non-finite", "velocity limit", "solver failure", "energy balance", ...
  [[noreturn]] void raise() const { throw NumericalError(message, time, joint, cause); }
};

// A failed file operation: the file, the operation ("write", "close", "rename",
// ...) and the operating system's message ("No space left on device").
class IoError : public Error {
 public:
  IoError(std::string file, std::string operation, std::string os_message)
      : Error("cannot " + operation + " '" + file + "': " + os_message),
        file_(std::move(file)),
        operation_(std::move(operation)),
        os_message_(std::move(os_message)) {}
  // The same with a message of the caller's own wording.
  IoError(const std::string& message, std::string file, std::string operation, std::string os_message)
      : Error(message), file_(std::move(file)), operation_(std::move(operation)), os_message_(std::move(os_message)) {}
  const std::string& file() const { return file_; }
  const std::string& operation() const { return operation_; }
  const std::string& os_message() const { return os_message_; }

 private:
  std::string file_, operation_, os_message_;
};

// A check ran to the end and its verdict is "NOT met" (the cross-check's
// acceptance lines): not a failure of the program, but not a success either.
class CheckNotMet : public Error {
 public:
  using Error::Error;
};

}  // namespace whip
