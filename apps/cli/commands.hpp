// The `whip` subcommands. Each apps/cli/cmd_<name>.cpp defines one
// `void register_<name>(CLI::App&)`, declared here, and main.cpp calls it.
//
// To add a subcommand (e.g. `whip simulate`):
//   1. write apps/cli/cmd_simulate.cpp with `void whip::cli::register_simulate(CLI::App& app)`:
//      create the subcommand, call add_model_options() for the shared model
//      options, add your own, and set its callback (see cmd_forward.cpp);
//   2. declare it below;
//   3. add one `register_simulate(app);` line in main.cpp.
// Report bad input by throwing whip::InputError (exit 2) and numerical failure
// by throwing NumericalError (exit 3); main.cpp maps them to exit codes.
#pragma once
#include <stdexcept>

#include "core/error.hpp"
#include "core/numerical_error.hpp"

namespace CLI {
class App;
}

namespace whip::cli {

// Exit codes of the `whip` command (also in `whip --help` and README.md).
enum ExitCode : int {
  exit_ok = 0,
  exit_internal = 1,   // unexpected internal error (a bug: please report it), or a failed plot script
  exit_bad_input = 2,  // bad command line, option value, list or model file
  exit_numerical = 3,  // numerical failure: singular state, divergence
};

// A singular state or a diverged computation: exit code 3 (core/numerical_error.hpp).
using NumericalError = whip::NumericalError;

// A helper program failed (the matplotlib script of --plot): exit code 1,
// reported without the "internal error" prefix of a bug.
class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

void register_info(CLI::App& app);
void register_forward(CLI::App& app);
void register_evaluate(CLI::App& app);
void register_optimize(CLI::App& app);
void register_simulate(CLI::App& app);
void register_energy(CLI::App& app);
void register_integrators(CLI::App& app);
void register_landscape(CLI::App& app);
void register_compare_optimizers(CLI::App& app);
void register_modes(CLI::App& app);
void register_fit(CLI::App& app);
void register_spectrum(CLI::App& app);
void register_decay_fit(CLI::App& app);
void register_export_mjcf(CLI::App& app);
void register_crosscheck(CLI::App& app);
void register_bench(CLI::App& app);

}  // namespace whip::cli
