#if WHIP_WITH_MUJOCO
#include "apps/cli/crosscheck_common.hpp"

#include <cmath>

#include <fmt/format.h>

#include "apps/cli/list_parse.hpp"
#include "core/error.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::cli {
namespace {

nlohmann::json optional_number(const std::optional<double>& x) {
  return x ? nlohmann::json(*x) : nlohmann::json(nullptr);
}

}  // namespace

double crosscheck_step(const IntegratorCliOptions& options) {
  const IntegratorOptions io = resolve_integrator(options);
  if (io.kind != IntegratorKind::semi_implicit_euler || io.explicit_damping)
    throw InputError(fmt::format("--integrator {}{}: expected semi-implicit-euler, the scheme of MuJoCo's Euler",
                                 to_string(io.kind), io.explicit_damping ? " --explicit-damping" : ""));
  return io.dt;
}

mujoco::StateDraw state_draw(const CrosscheckOptions& o) {
  mujoco::StateDraw d;
  d.states = o.states;
  d.seed = o.seed;
  d.max_cond = o.max_cond;
  return d;
}

long release_sample_every(double h) {
  const long every = std::lround(0.02 / h);
  if (every < 1 || std::abs(static_cast<double>(every) * h - 0.02) > 1e-9 * h)
    throw InputError(fmt::format("--dt {}: expected a step that divides the 0.02 s energy sample interval", h));
  return every;
}

Eigen::VectorXd crosscheck_params(const CrosscheckOptions& o, const WhipTask& task) {
  const int n = task.parameter_count();
  if (!o.params.empty()) return parse_vector(o.params, "--params", n, fmt::format("{} task parameters", n));
  const ModelOptions& mo = o.task.model;
  if (!mo.preset && (mo.model_file || mo.nodes))
    throw InputError("no --params for a model that is not a preset: expected --params (the thesis's optima are per preset)");
  const int target = task.kind() == TaskKind::spatial ? o.task.target_index : 1;
  const Eigen::VectorXd p = thesis_optimum(to_string(task.kind()), mo.preset.value_or("fitted"), target).params_vector();
  if (task.model().summary.arm_dof == 3 && task.space().family == MovementFamily::single)
    return with_wrist(p);  // the planar-wrist arm: the thesis's movement, the wrist kept straight
  return p;
}

void add_dynamics(nlohmann::json& j, const mujoco::DynamicsCheck& c) {
  j["states"] = c.states;
  j["state_draws"] = c.draws;
  j["max_cond_M"] = c.max_cond;
  j["qacc_max_rel_err"] = c.qacc_max_rel_err;
  j["qacc_worst_cond_M"] = c.qacc_worst_cond;
  j["mass_matrix_max_rel_err"] = c.mass_matrix_max_rel_err;
  j["energy_max_rel_err"] = c.energy_max_rel_err;
}

void add_release(nlohmann::json& j, const mujoco::ReleaseCheck& c, double duration) {
  j["release_duration_s"] = duration;
  j["release_samples"] = c.samples;
  j["release_energy_max_rel_err"] = c.energy_max_rel_err;
  j["E0"] = c.E0;
  j["drift_ours"] = c.drift_ours;
  j["drift_mujoco"] = c.drift_mujoco;
  j["tip_diff_1s_m"] = c.tip_diff_1s_m;
  j["tip_diff_end_m"] = c.tip_diff_end_m;
  j["q_diff_end_rad"] = c.q_diff_end_rad;
}

void add_task(nlohmann::json& j, const mujoco::TaskCheck& c) {
  j["tip_diff_1s_m"] = c.tip_diff_1s_m;
  j["tip_diff_end_m"] = c.tip_diff_end_m;
  j["L_star_ours"] = c.L_star_ours;
  j["L_star_mujoco"] = c.L_star_mujoco;
  j["L_star_diff_m"] = std::abs(c.L_star_ours - c.L_star_mujoco);
  j["t_star_ours"] = c.t_star_ours;
  j["t_star_mujoco"] = c.t_star_mujoco;
  j["steps"] = c.steps;
}

void add_timing(nlohmann::json& j, const std::optional<HeadToHead>& t) {
  j["step_us_ours"] = t ? nlohmann::json(t->us_ours) : nlohmann::json(nullptr);
  j["step_us_mujoco"] = t ? optional_number(t->us_mujoco) : nlohmann::json(nullptr);
  j["step_us_mj_step_alone"] = t ? optional_number(t->us_mj_step) : nlohmann::json(nullptr);
  j["speedup"] = t ? optional_number(t->speedup()) : nlohmann::json(nullptr);
}

}  // namespace whip::cli
#endif
