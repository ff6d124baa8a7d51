// `whip crosscheck` on one model or one task (MuJoCo builds only).
#if WHIP_WITH_MUJOCO
#include <cmath>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/crosscheck_cli.hpp"
#include "apps/cli/crosscheck_common.hpp"
#include "apps/cli/head_to_head.hpp"
#include "apps/mujoco/mj_crosscheck.hpp"

namespace whip::cli {
namespace {

void print(const nlohmann::json& j, bool json) {
  if (json) {
    fmt::print("{}\n", j.dump());
    return;
  }
  for (const auto& [key, value] : j.items()) {
    if (value.is_number_float())
      fmt::print("{:<28} {:.6g}\n", key, value.get<double>());
    else
      fmt::print("{:<28} {}\n", key, value.dump());
  }
}

void run_model(const CrosscheckOptions& o) {
  const ModelConfig config = resolve_model(o.task.model);
  const Model model = config.build();
  const double h = crosscheck_step(o.task.integrator);
  nlohmann::json j = {{"mode", "model"}, {"model", config.description}, {"dof", model.nv}};
  add_dynamics(j, mujoco::check_dynamics(model, state_draw(o)));
  const double duration = o.duration_given ? o.task.duration : 60.0;
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nv);
  q0[0] = o.angle;
  add_release(j, mujoco::check_release(model, q0, duration, h, release_sample_every(h)), duration);
  j["L_star_ours"] = nullptr;
  j["L_star_mujoco"] = nullptr;
  add_timing(j, o.timing ? std::optional(time_free(model, q0, h, o.repeats, o.timing_steps, std::lround(duration / h))) : std::nullopt);
  print(j, o.json);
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
  add_timing(j, o.timing ? std::optional(time_task(task, params, o.repeats, o.timing_steps)) : std::nullopt);
  print(j, o.json);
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
