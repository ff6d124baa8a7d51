// `whip simulate`: one run of any model from an initial state, recorded as CSV
// (t, q, qd, kinetic, gravity, spring, total energy, tip x, y, z).
#include <cmath>
#include <sstream>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/integrator_options.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/model_options.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/simulate_setup.hpp"
#include "core/checked_number.hpp"
#include "core/direction_node.hpp"
#include "core/error.hpp"
#include "integrators/inputs.hpp"
#include "core/size_budget.hpp"
#include "core/io/output_file.hpp"
#include "core/io/provenance.hpp"
#include "dynamics/configuration.hpp"
#include "integrators/simulation.hpp"
#include "optimize/task_settings.hpp"

namespace whip::cli {
namespace {

void run_simulate(const SimulateOptions& o) {
  const Model model = resolve_model(o.model).build();
  const IntegratorOptions io = resolve_integrator(o.integrator);
  const Eigen::VectorXd q0 = initial_angles(o, model);
  const Eigen::VectorXd qd0 = o.qd.empty() ? Eigen::VectorXd::Zero(model.nv) : parse_vector(o.qd, "--qd", model.nv);
  SimulationOptions so;
  so.duration = o.duration;
  so.sample_rate = o.sample_rate;
  check_positive(o.duration, "--duration");
  so.validate();
  Inputs inputs;
  inputs.base = pivot_excitation(o);
  std::optional<OutputFile> csv;
  if (!o.out.empty()) csv.emplace(o.out);  // created now: a bad path is bad input (exit 2)

  Simulator sim(model, inputs, io);
  const SimulationResult r = sim.run(q0, qd0, so);
  if (csv) {  // only the samples before a divergence
    std::ostringstream text;
    write_csv(text, r.trajectory);
    *csv << csv_provenance_line(make_provenance(simulate_settings(o, model, io, q0, qd0))) << text.str();
    csv->commit();
  }

  const Trajectory& tr = r.trajectory;
  const bool any = tr.rows > 0;
  const double e0 = any ? tr.total_energy(0) : NAN, e1 = any ? tr.total_energy(tr.rows - 1) : NAN;
  const std::string cause = r.ok() ? "ok" : r.failure->cause;
  const char* status = cause == "ok" || cause == "singular" ? cause.c_str() : cause == "solver failure" ? "solver_failure" : "diverged";
  if (o.json) {
    nlohmann::json j = {{"status", status},
                        {"integrator", to_string(io.kind)},
                        {"dt", io.dt},
                        {"dof", model.nv},
                        {"nq", model.nq},
                        {"duration", o.duration},
                        {"samples", tr.rows},
                        {"t_end", any ? tr.t(tr.rows - 1) : 0.0},
                        {"E0", e0},
                        {"E_end", e1},
                        {"drift_rel", (e1 - e0) / std::abs(e0)},
                        {"max_balance", r.max_balance},
                        {"steps", r.stats.steps},
                        {"evaluations", r.stats.evaluations},
                        {"wall_s", r.wall_s}};
    if (any) j["tip_end"] = {tr.samples(tr.rows - 1, tr.col_tip()), tr.samples(tr.rows - 1, tr.col_tip() + 1),
                             tr.samples(tr.rows - 1, tr.col_tip() + 2)};
    if (!r.ok()) j.update({{"message", r.failure->message}, {"cause", cause}, {"failure_time", r.failure->time}});
    print_json(j);
  } else if (r.ok()) {
    fmt::print("{} samples to t = {:.6g} s with {} ({} steps, {} evaluations, {:.3f} s)\n", tr.rows,
               tr.t(tr.rows - 1), to_string(io.kind), r.stats.steps, r.stats.evaluations, r.wall_s);
    fmt::print("energy {:.12g} J -> {:.12g} J (relative change {:.3e})\n", e0, e1, (e1 - e0) / std::abs(e0));
  }
  if (!r.ok()) r.failure->raise();
}

}  // namespace

void register_simulate(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand("simulate", "Simulate a model from an initial state; CSV of states, energies, tip");
  add_model_options(*sub, o->model);
  add_integrator_options(*sub, o->integrator);
  const auto number = [&](const char* name, auto& out, const std::string& help) {
    add_number_option(*sub, name, out, help);
  };
  number("--angle", o->angle, "Initial state: the straight chain rotated by A [rad] about the pivot (x-z plane)");
  sub->add_option("--q", o->q,
                  "Initial configuration, LIST of nq numbers: joint angles [rad], and a unit quaternion w, x, y, z "
                  "(the node's rotation relative to its parent) per direction node (not with --angle)")
      ->type_name("LIST");
  sub->add_option("--qd", o->qd, "Initial joint velocities, LIST of DOF numbers [rad/s] (default: all zero)")
      ->type_name("LIST");
  number("--duration", o->duration, "Simulated time T [s]");
  sub->get_option("--duration")->required();
  number("--sample-rate", o->sample_rate, fmt::format("Samples per second [Hz] (default {})", SimulationOptions{}.sample_rate));
  number("--amplitude", o->amplitude, "Pivot excitation eq. 4.1: amplitude A [m] (off unless given)");
  number("--start", o->start, "Pivot excitation start t0 [s] " + default_note(ExcitationDefaults::start));
  number("--width", o->width, "Pivot excitation duration w [s] " + default_note(ExcitationDefaults::width));
  sub->add_option("--out", o->out, "Write the samples as CSV to FILE")->type_name("FILE.csv");
  add_json_flag(*sub, o->json, "{status, E0, E_end, drift_rel, steps, wall_s, ...}");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_simulate(*o); });
}

}  // namespace whip::cli
