#include "apps/cli/head_to_head.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "apps/studies/engine_timing.hpp"

#if WHIP_WITH_MUJOCO
#include "apps/mujoco/mj_run.hpp"
#endif

namespace whip::cli {
namespace {

// Times `ours` against MuJoCo runs (when built in) made by `mujoco(bool controlled)`.
template <class MakeMujoco>
HeadToHead time_all(Stepper& ours, [[maybe_unused]] MakeMujoco mujoco, int rounds, long steps, long horizon) {
  std::vector<Stepper*> steppers{&ours};
#if WHIP_WITH_MUJOCO
  std::unique_ptr<Stepper> controlled = mujoco(true), bare = mujoco(false);
  steppers.push_back(controlled.get());
  if (bare) steppers.push_back(bare.get());
#endif
  const std::vector<double> us = time_alternately(steppers, rounds, steps, horizon);
  HeadToHead r;
  r.us_ours = us[0];
  if (us.size() > 1) {
    r.us_mujoco = us[1];
    r.us_mj_step = us.size() > 2 ? us[2] : us[1];
  }
  return r;
}

}  // namespace

HeadToHead time_task(const WhipTask& task, const Eigen::VectorXd& params, int rounds, long steps) {
  TaskInputs setup = task.inputs(params);
  IntegratorRun ours(task.model(), setup.inputs, task.options().integrator, setup.q0);
  const auto mujoco = [&](bool controlled) -> std::unique_ptr<Stepper> {
#if WHIP_WITH_MUJOCO
    return std::make_unique<mujoco::MujocoRun>(task.model(), task.options().integrator.dt, setup.q0,
                                               controlled ? setup.inputs.torque : TorqueFn{}, task.options().target);
#else
    (void)controlled;
    return nullptr;
#endif
  };
  const long horizon = std::lround(task.options().duration / task.options().integrator.dt);
  return time_all(ours, mujoco, rounds, steps, std::max(horizon, steps));
}

std::optional<double> time_task_alone(const WhipTask& task, const Eigen::VectorXd& params, bool mujoco, int rounds,
                                      long steps) {
  TaskInputs setup = task.inputs(params);
  const long horizon = std::max(std::lround(task.options().duration / task.options().integrator.dt), steps);
  std::unique_ptr<Stepper> run;
  if (!mujoco) {
    run = std::make_unique<IntegratorRun>(task.model(), setup.inputs, task.options().integrator, setup.q0);
  } else {
#if WHIP_WITH_MUJOCO
    run = std::make_unique<mujoco::MujocoRun>(task.model(), task.options().integrator.dt, setup.q0,
                                              setup.inputs.torque, task.options().target);
#else
    return std::nullopt;
#endif
  }
  return time_alternately({run.get()}, rounds, steps, horizon)[0];
}

HeadToHead time_free(const Model& model, const Eigen::VectorXd& q0, double h, int rounds, long steps, long horizon) {
  IntegratorOptions io;
  io.dt = h;
  IntegratorRun ours(model, Inputs{}, io, q0);
  const auto mujoco = [&](bool controlled) -> std::unique_ptr<Stepper> {
#if WHIP_WITH_MUJOCO
    if (!controlled) return nullptr;  // nothing to control: the run is mj_step alone
    return std::make_unique<mujoco::MujocoRun>(model, h, q0);
#else
    (void)controlled;
    return nullptr;
#endif
  };
  return time_all(ours, mujoco, rounds, steps, horizon);
}

}  // namespace whip::cli
