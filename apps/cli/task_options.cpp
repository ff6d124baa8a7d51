#include "apps/cli/task_options.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/cli/list_parse.hpp"
#include "apps/cli/number_option.hpp"
#include "core/error.hpp"

namespace whip::cli {

void add_task_options(CLI::App& app, TaskCliOptions& o) {
  app.add_option("--task", o.task, "planar (ch. 7, 2-DOF arm; 3-DOF with --arm planar-wrist) or spatial (ch. 8, 4-DOF arm)")->group("Task");
  app.add_option("--target", o.target, "Target X,Y,Z [m] (default: 0.01 m beyond the reach along +x)")
      ->type_name("X,Y,Z")
      ->group("Task");
  app.add_option_function<std::string>(
         "--target-index",
         [&o](const std::string& v) {
           o.target_index = parse_integer(v, "--target-index");
           o.target_index_given = true;
         },
         "Spatial target 1, 2 or 3 (table 8.2), or the authors' later 4, 5, 6 (at full reach)")
      ->type_name("INT")
      ->group("Task");
  const studies::TaskSetupOptions defaults;
  add_number_option(app, "--duration", o.duration, "Simulated time T [s] " + default_note(defaults.duration))
      ->type_name("FLOAT")
      ->group("Task");
  add_number_option(app, "--t0", o.activation_time,
                    "Movement start t0 [s]; before it only gravity compensation acts " +
                        default_note(defaults.activation_time))
      ->type_name("FLOAT")
      ->group("Task");
  app.add_option("--movement", o.movement,
                 "Movement family: single (default; phi_i, phi_f, D), two (eq. 2.2, m = 2: phi_i, phi_m, phi_f, D1, "
                 "b2_frac, D2_extra) or oscillation (single + windowed sinusoid: ..., A per joint, f, psi); bounds in "
                 "data/movements/bounds.json")
      ->group("Task");
  app.add_option("--stiffness-matrix", o.stiffness_matrix,
                 "The arm's K and B: thesis (eq. 8.2 as printed, default) or symmetric (their symmetric part, as the "
                 "authors' later code)")
      ->type_name("thesis|symmetric")
      ->group("Task");
  app.add_option("--contacts", o.contacts, "MuJoCo 2.2's soft self-contact (docs/contacts.md): off (default) or on")
      ->check(CLI::IsMember({"on", "off"}))->group("Task");
  add_model_options(app, o.model);
  add_integrator_options(app, o.integrator);
}

void add_objective_option(CLI::App& app, TaskCliOptions& o) {
  app.add_option("--objective", o.objective,
                 "What the optimiser minimises: L-star (default, the tip-to-target minimum), tip-speed (the "
                 "largest tip speed over the run, maximised; a diverging run is a failed evaluation) or hit (the "
                 "authors': the last 15 nodes' distance to the target, 0 within 0.05 m)")
      ->type_name("L-star|tip-speed|hit")
      ->group("Task");
}

void add_accuracy_option(CLI::App& app, TaskCliOptions& o) {
  app.add_option("--accuracy", o.accuracy,
                 "thesis (default: L* the minimum over the steps of the integrator) or converged (L* the closest "
                 "approach in continuous time, RK4 or the IMEX scheme at a step chosen for the model; within 0.05 mm "
                 "of CVODE, docs/results.md)")
      ->type_name("thesis|converged")
      ->group("Task");
}

const FlagNames& task_flag_names() {
  static const FlagNames names = {{"duration", "--duration"},
                                  {"activation time", "--t0"},
                                  {"trajectory file", "--out"},
                                  {"trajectory rate", "--sample-rate"},
                                  {"output directory", "--out"},
                                  {"output file", "--out"},
                                  {"target index", "--target-index"},
                                  {"target", "--target"}};
  return names;
}

ModelConfig resolve_task_model(const TaskCliOptions& o) {
  const TaskKind kind = parse_task_kind(o.task);
  ModelOptions mo = o.model;
  if (!mo.preset && !mo.model_file && !mo.nodes) mo.preset = "fitted";
  const std::string arm = to_string(kind);
  const bool wrist = kind == TaskKind::planar && mo.arm && *mo.arm == to_string(ArmKind::planar_wrist);
  if (mo.arm && *mo.arm != arm && !wrist)
    throw InputError(fmt::format("--arm {} with --task {}: expected --arm {}{} (or no --arm)", *mo.arm, arm, arm,
                                 kind == TaskKind::planar ? " or planar-wrist" : ""));
  if (!wrist) mo.arm = arm;
  return resolve_model(mo);
}

namespace {

// Everything but the model.
studies::TaskSetupOptions timing_options(const TaskCliOptions& o) {
  studies::TaskSetupOptions s;
  s.kind = parse_task_kind(o.task);
  s.integrator = resolve_integrator(o.integrator);
  s.accuracy = parse_task_accuracy(o.accuracy);
  const IntegratorCliOptions defaults;
  if (s.accuracy == TaskAccuracy::converged &&
      (o.integrator.integrator != defaults.integrator || o.integrator.dt || o.integrator.explicit_damping))
    throw InputError("--accuracy converged chooses its own integrator (RK4 or imex at the model's step): "
                     "expected no --integrator, --dt or --explicit-damping with it");
  if (!o.target.empty()) s.target = Vec3(parse_vector(o.target, "--target", 3, "X,Y,Z"));
  s.target_index = o.target_index;
  if (o.target_index_given && s.kind != TaskKind::spatial)
    throw InputError(fmt::format("--target-index {} with --task {}: expected it only with --task spatial (the planar "
                                 "target is --target)",
                                 o.target_index, o.task));
  if (o.target_index_given && !o.target.empty())
    throw InputError("--target-index with --target: expected one of them (--target gives the target itself)");
  s.duration = o.duration;
  s.activation_time = o.activation_time;
  s.movement = parse_movement_family(o.movement);
  s.objective = parse_task_objective(o.objective);
  s.stiffness_matrix = parse_stiffness_matrix(o.stiffness_matrix);
  s.contacts = o.contacts == "on";
  s.model_file = o.model.model_file.value_or("");
  return s;
}

}  // namespace

studies::TaskSetupOptions task_setup_options(const TaskCliOptions& o) {
  studies::TaskSetupOptions s = timing_options(o);
  s.model = resolve_task_model(o);
  return s;
}

ResolvedTask resolve_task(const TaskCliOptions& o) {
  const studies::TaskSetupOptions s = task_setup_options(o);
  return with_flags(task_flag_names(), [&] { return studies::make_task(s); });
}

ResolvedTask resolve_preset_task(const TaskCliOptions& base, const std::string& task, const std::string& preset,
                                 int target) {
  const studies::TaskSetupOptions s = timing_options(base);
  return with_flags(task_flag_names(),
                    [&] { return studies::make_preset_task(s, parse_task_kind(task), preset, target); });
}

}  // namespace whip::cli
