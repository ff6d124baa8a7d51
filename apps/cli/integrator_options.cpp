#include "apps/cli/integrator_options.hpp"

#include <utility>

#include <fmt/format.h>

#include <CLI/CLI.hpp>

#include "apps/cli/list_parse.hpp"
#include "apps/cli/number_option.hpp"
#include "core/error.hpp"

namespace whip::cli {

void add_integrator_options(CLI::App& app, IntegratorCliOptions& o) {
  const char* group = "Integrator";
  app.add_option("--integrator", o.integrator,
                 "semi-implicit-euler (default, MuJoCo's Euler), symplectic, rk4, cvode, imex (ARS(2,3,3), the "
                 "dampers implicit)")
      ->group(group);
  const auto number = [&](const char* name, std::optional<double>& out, const std::string& help) {
    add_number_option(app, name, out, help)->group(group);
  };
  const IntegratorOptions defaults;
  number("--dt", o.dt, "Step h [s] " + default_note(defaults.dt) + "; CVODE: its maximum step");
  number("--rtol", o.rtol, "CVODE relative tolerance " + default_note(defaults.rtol));
  number("--atol", o.atol, "CVODE absolute tolerance " + default_note(defaults.atol));
  app.add_flag("--adams", o.adams, "CVODE: Adams-Moulton instead of BDF")->group(group);
  app.add_flag("--explicit-damping", o.explicit_damping,
               "semi-implicit-euler ablation: integrate joint damping explicitly")
      ->group(group);
  number("--energy-tolerance", o.energy_tolerance,
         "Divergence when |E - E0 - work| exceeds this times the energy scale " +
             default_note(DivergencePolicy{}.energy_tolerance) + "; 0: off; docs/conventions.md");
}

IntegratorOptions resolve_integrator(const IntegratorCliOptions& o, double grid_dt) {
  IntegratorOptions io;
  io.kind = parse_integrator(o.integrator);
  const bool cvode = io.kind == IntegratorKind::cvode;
  for (const auto& [given, flag] : {std::pair{o.rtol.has_value(), "--rtol"}, {o.atol.has_value(), "--atol"},
                                    {o.adams, "--adams"}})
    if (given && !cvode)
      throw InputError(fmt::format("{} with --integrator {}: expected it only with --integrator cvode (it would have "
                                   "no effect)",
                                   flag, o.integrator));
  if (o.explicit_damping && io.kind != IntegratorKind::semi_implicit_euler)
    throw InputError(fmt::format("--explicit-damping with --integrator {}: expected it only with semi-implicit-euler",
                                 o.integrator));
  io.dt = o.dt.value_or(grid_dt);
  if (io.kind == IntegratorKind::cvode && o.dt) io.max_step = *o.dt;
  if (o.rtol) io.rtol = *o.rtol;
  if (o.atol) io.atol = *o.atol;
  io.adams = o.adams;
  io.explicit_damping = o.explicit_damping;
  if (o.energy_tolerance) io.divergence.energy_tolerance = *o.energy_tolerance;
  io.validate();
  return io;
}

}  // namespace whip::cli
