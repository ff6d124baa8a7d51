#include "apps/task_options.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/list_parse.hpp"
#include "core/error.hpp"

namespace whip::cli {

void add_task_options(CLI::App& app, TaskCliOptions& o) {
  app.add_option("--task", o.task, "planar (ch. 7, 2-DOF arm) or spatial (ch. 8, 4-DOF arm)")->group("Task");
  app.add_option("--target", o.target, "Target X,Y,Z [m] (default: 0.01 m beyond the reach along +x)")
      ->type_name("X,Y,Z")
      ->group("Task");
  app.add_option("--target-index", o.target_index, "Spatial target 1, 2 or 3 (table 8.2)")->group("Task");
  app.add_option("--duration", o.duration, "Simulated time T [s] (default 3)")->group("Task");
  app.add_option("--t0", o.activation_time, "Movement start t0 [s]; before it only gravity compensation acts (default 0.1)")
      ->group("Task");
  app.add_option("--movement", o.movement,
                 "Movement family: single (default; phi_i, phi_f, D), two (eq. 2.2, m = 2: phi_i, phi_m, phi_f, D1, "
                 "b2_frac, D2_extra) or oscillation (single + windowed sinusoid: ..., A per joint, f, psi); bounds in "
                 "data/movements/bounds.json")
      ->group("Task");
  add_model_options(app, o.model);
  add_integrator_options(app, o.integrator);
}

ResolvedTask resolve_task(const TaskCliOptions& o) {
  const TaskKind kind = parse_task_kind(o.task);
  ModelOptions mo = o.model;
  if (!mo.preset && !mo.model_file && !mo.nodes) mo.preset = "fitted";
  const std::string arm = to_string(kind);
  if (mo.arm && *mo.arm != arm)
    throw InputError(fmt::format("--arm {} with --task {}: expected --arm {} (or no --arm)", *mo.arm, arm, arm));
  mo.arm = arm;
  ResolvedTask r;
  const ModelConfig config = resolve_model(mo);
  r.model_description = config.description;
  r.model = std::make_unique<Model>(config.build());
  if (!(o.duration > 0.0) || !std::isfinite(o.duration))
    throw InputError(fmt::format("--duration {}: expected a finite time > 0", o.duration));
  if (!(o.activation_time >= 0.0) || !std::isfinite(o.activation_time))
    throw InputError(fmt::format("--t0 {}: expected a finite time >= 0", o.activation_time));
  TaskOptions to;
  to.duration = o.duration;
  to.activation_time = o.activation_time;
  to.integrator = resolve_integrator(o.integrator);
  to.movement = parse_movement_family(o.movement);
  to.gains = kind == TaskKind::planar ? ImpedanceGains::planar() : ImpedanceGains::spatial();
  if (o.target.empty()) {  // a model file's target (MJCF), else the task's
    to.target = config.target ? *config.target : default_target(*r.model, kind, o.target_index);
  } else {
    const Eigen::VectorXd t = parse_vector(o.target, "--target", 3, "X,Y,Z");
    to.target = t;
  }
  r.task = std::make_unique<WhipTask>(*r.model, kind, to);
  return r;
}

ResolvedTask resolve_preset_task(TaskCliOptions base, const std::string& task, const std::string& preset, int target) {
  base.task = task;
  base.model = ModelOptions{};
  base.model.preset = preset;
  base.target_index = target;
  base.target.clear();
  return resolve_task(base);
}

}  // namespace whip::cli
