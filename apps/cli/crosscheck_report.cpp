// `whip crosscheck` on one model or one task (MuJoCo builds only).
#if WHIP_WITH_MUJOCO
#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/crosscheck_cli.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/crosscheck_common.hpp"
#include "apps/cli/head_to_head.hpp"
#include "apps/mujoco/mj_crosscheck.hpp"
#include "core/error.hpp"
#include "core/io/mjcf_import.hpp"
#include "core/io/model_file.hpp"
#include "dynamics/configuration.hpp"

namespace whip::cli {
namespace {

void print(const nlohmann::json& j, bool json) {
  if (json) {
    print_json(j);
    return;
  }
  for (const auto& [key, value] : j.items()) {
    if (value.is_number_float())
      fmt::print("{:<28} {:.6g}\n", key, value.get<double>());
    else
      fmt::print("{:<28} {}\n", key, value.dump());
  }
}

// The verdict of one model or task: adds "acceptance" to `j`, prints, and throws
// CheckNotMet (exit code 5) when a bound is not met.
void conclude(nlohmann::json& j, const CrosscheckOptions& o) {
  const double dyn = std::max(j["qacc_max_rel_err"].get<double>(), j["mass_matrix_max_rel_err"].get<double>());
  const double tip = j["tip_diff_1s_m"].get<double>();
  const bool dyn_ok = dyn <= o.tolerance, tip_ok = tip <= o.tip_tolerance;
  j["acceptance"] = {{"qacc_and_M", dyn_ok}, {"tip_1s", tip_ok}, {"tolerance", o.tolerance},
                     {"tip_tolerance", o.tip_tolerance}};
  print(j, o.json);
  if (!dyn_ok || !tip_ok)
    throw CheckNotMet(fmt::format("cross-check NOT met: qacc/M relative error {:.3g} (bound {:g}) {}, tip at 1 s {:.3g} m "
                                  "(bound {:g} m) {}",
                                  dyn, o.tolerance, dyn_ok ? "met" : "NOT met", tip, o.tip_tolerance,
                                  tip_ok ? "met" : "NOT met"));
}

void run_model(const CrosscheckOptions& o) {
  const ModelConfig config = resolve_model(o.task.model);
  const Model model = config.build();
  const double h = crosscheck_step(o.task.integrator);
  nlohmann::json j = {{"mode", "model"}, {"model", config.description}, {"dof", model.nv}};
  add_dynamics(j, mujoco::check_dynamics(model, state_draw(o)));
  const double duration = o.duration_given ? o.task.duration : 60.0;
  Eigen::VectorXd q0 = neutral_configuration(model);  // the first rate turned by the angle (a ball: about body x)
  integrate_configuration(model, q0, Eigen::VectorXd::Unit(model.nv, 0), o.angle);
  add_release(j, mujoco::check_release(model, q0, duration, h, release_sample_every(h)), duration);
  j["L_star_ours"] = nullptr;
  j["L_star_mujoco"] = nullptr;
  add_timing(j, o.timing ? std::optional(time_free(model, q0, h, o.repeats, o.timing_steps, std::lround(duration / h))) : std::nullopt);
  conclude(j, o);
}

void run_task(const CrosscheckOptions& o) {
  const ResolvedTask r = resolve_task(o.task);
  crosscheck_step(o.task.integrator);
  const WhipTask& task = *r.task;
  const Eigen::VectorXd params = crosscheck_params(o, task);
  nlohmann::json j = {{"mode", "task"},
                      {"task", to_string(task.kind())},
                      {"model", r.model_description},
                      {"dof", task.model().nv},
                      {"params", std::vector<double>(params.data(), params.data() + params.size())}};
  add_dynamics(j, mujoco::check_dynamics(task.model(), state_draw(o)));
  add_task(j, mujoco::check_task(task, params));
  const ModelOptions& m = o.task.model;
  const bool as_in_file = !(m.nodes || m.length || m.mass || m.stiffness || m.damping || m.node_radius || m.spatial);
  if (m.model_file && is_mjcf_file(*m.model_file) && as_in_file) {  // MuJoCo on the MJCF file itself, contacts off
    const MjcfImport in = load_mjcf_file(*m.model_file, MjcfImportOptions{m.arm_joints, false});
    const mujoco::MjcfFile file{*m.model_file, in.joint_names, in.tree.tip_name, in.tree.tip_is_site};
    const mujoco::TaskCheck c = mujoco::check_task(task, params, &file);
    j["file_L_star_mujoco"] = c.L_star_mujoco;
    j["file_t_star_mujoco"] = c.t_star_mujoco;
    j["file_tip_diff_1s_m"] = c.tip_diff_1s_m;
  }
  add_timing(j, o.timing ? std::optional(time_task(task, params, o.repeats, o.timing_steps)) : std::nullopt);
  conclude(j, o);
}

}  // namespace

void run_crosscheck(const CrosscheckOptions& o) {
  if (o.task_given)
    run_task(o);
  else
    run_model(o);
}

}  // namespace whip::cli
#endif
