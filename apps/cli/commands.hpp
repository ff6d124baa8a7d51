// The `whip` subcommands. Each apps/cli/cmd_<name>.cpp defines one
// `void register_<name>(CLI::App&)`, declared here, and main.cpp calls it.
//
// To add a subcommand (e.g. `whip simulate`):
//   1. write apps/cli/cmd_simulate.cpp with `void whip::cli::register_simulate(CLI::App& app)`:
//      create the subcommand, call add_model_options() for the shared model
//      options, add your own, and set its callback (see cmd_forward.cpp);
//   2. declare it below;
//   3. add one `register_simulate(app);` line in main.cpp.
// Report bad input by throwing whip::InputError (exit 2), numerical failure by
// throwing NumericalError (exit 3), a failed write by IoError (exit 4);
// main.cpp maps them to the exit codes of apps/cli/exit_codes.hpp.
#pragma once
#include <string>

#include "apps/cli/exit_codes.hpp"
#include "core/error.hpp"

namespace CLI {
class App;
}

namespace whip::cli {

// Library errors (whip::InputError, whip::NumericalError, whip::IoError) are
// used as they are; a failed plot script is an I/O failure (exit code 4).
using whip::InputError;
using whip::IoError;
using whip::NumericalError;

class PlotError : public IoError {
 public:
  explicit PlotError(const std::string& message) : IoError(message, "", "run a plot script", "") {}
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
void register_wrist(CLI::App& app);
void register_bench(CLI::App& app);
void register_results(CLI::App& app);
void register_animate(CLI::App& app);
void register_sweep(CLI::App& app);
void register_sensitivity(CLI::App& app);

}  // namespace whip::cli
