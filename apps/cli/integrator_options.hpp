// The integrator options shared by every `whip` subcommand that simulates:
//   --integrator semi-implicit-euler|symplectic|rk4|cvode  --dt H  --rtol R  --atol A
//   [--adams] [--explicit-damping] [--energy-tolerance X]
// Use in a subcommand:
//   add_integrator_options(*sub, opts->integrator);           // when registering
//   const whip::IntegratorOptions io = resolve_integrator(opts->integrator);  // in the callback
#pragma once
#include <optional>
#include <string>

#include "integrators/integrator.hpp"

namespace CLI {
class App;
}

namespace whip::cli {

struct IntegratorCliOptions {
  std::string integrator = "semi-implicit-euler";
  std::optional<double> dt, rtol, atol, energy_tolerance;
  bool adams = false;
  bool explicit_damping = false;
};

void add_integrator_options(CLI::App& app, IntegratorCliOptions& options);
// CVODE ignores --dt unless given, and then takes it as its maximum step;
// `grid_dt` is the fixed step (or the output grid of CVODE) when --dt is absent.
IntegratorOptions resolve_integrator(const IntegratorCliOptions& options, double grid_dt = 1e-4);

}  // namespace whip::cli
