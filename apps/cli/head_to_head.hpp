// Per-step cost of our engine and, when built in, MuJoCo's, timed alternately
// in one process (apps/studies/engine_timing.hpp): the whole controlled step of the whip
// task, or the free (unforced) step of any model.
#pragma once
#include <optional>

#include <Eigen/Core>

#include "optimize/whip_task.hpp"

namespace whip::cli {

struct HeadToHead {
  double us_ours = 0.0;
  std::optional<double> us_mujoco;   // controller + mj_step (the same controller as ours)
  std::optional<double> us_mj_step;  // mj_step alone, no controller
  std::optional<double> speedup() const {
    if (!us_mujoco) return std::nullopt;
    return *us_mujoco / us_ours;
  }
};

// The task at `params` from t = 0 over its duration T, in `rounds` rounds of
// `steps` steps (time_alternately with horizon T / h).
HeadToHead time_task(const WhipTask& task, const Eigen::VectorXd& params, int rounds, long steps);
// One engine alone (ours, or MuJoCo's controlled step when built in; none
// otherwise): the per-step cost [us] of the task at `params` when nothing else
// runs in the process (`whip bench`'s separate-process method).
std::optional<double> time_task_alone(const WhipTask& task, const Eigen::VectorXd& params, bool mujoco, int rounds,
                                      long steps);
// A free run of `model` from (q0, 0) under semi-implicit Euler at h, horizon `horizon` steps.
HeadToHead time_free(const Model& model, const Eigen::VectorXd& q0, double h, int rounds, long steps, long horizon);

}  // namespace whip::cli
