// Cross-checks of our engine against MuJoCo 2.2 on the same exported model:
// dynamics at random states, free (release) runs, and the whip task. Every
// comparison uses the exact inertia (placeholders set to 0, see mj_whip.hpp).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/constants.hpp"
#include "apps/mujoco/mj_whip.hpp"
#include "core/model.hpp"
#include "optimize/whip_task.hpp"

namespace whip::mujoco {

// Random states: q_i ~ U(-q_range, q_range), qd_i ~ U(-qd_range, qd_range),
// tau_i ~ U(-tau_range, tau_range), redrawn while cond(M(q)) > max_cond.
struct StateDraw {
  int states = 100;
  std::uint64_t seed = 2022;
  double q_range = pi;
  double qd_range = 5.0;
  double tau_range = 1.0;
  double max_cond = 1e8;
  void validate() const;
};

// Each error is max over states of max_i |ours_i - mujoco_i| / max_i |mujoco_i|.
struct DynamicsCheck {
  int states = 0, draws = 0;  // accepted states, all draws (the rest had cond(M) > max_cond)
  double max_cond = 0.0;      // the largest cond(M) among the accepted
  double qacc_max_rel_err = 0.0, mass_matrix_max_rel_err = 0.0;
  double qacc_worst_cond = 0.0;     // cond(M) at the state of the largest qacc error
  double energy_max_rel_err = 0.0;  // over (kinetic, potential) against mjData.energy
};
DynamicsCheck check_dynamics(const Model& model, const StateDraw& draw);

// A free run from (q0, 0), no inputs, semi-implicit Euler against MuJoCo's
// Euler at step h; energies every `sample_every` steps (aligned by step index).
struct ReleaseCheck {
  int samples = 0;
  double energy_max_rel_err = 0.0;  // max_k |E_ours - E_mj| / max_k |E_mj|
  double E0 = 0.0, drift_ours = 0.0, drift_mujoco = 0.0;  // (E_end - E0) / |E0|
  double tip_diff_1s_m = 0.0, tip_diff_end_m = 0.0;
  double q_diff_end_rad = 0.0;  // max_i |q_i| difference of the end states
  std::vector<double> t, energy_ours, energy_mujoco;
};
ReleaseCheck check_release(const Model& model, const Eigen::VectorXd& q0, double duration, double h,
                           long sample_every);

// The whip task at `params` under both engines (semi-implicit Euler at the
// task's h against MuJoCo's Euler), the same controller on both.
struct TaskCheck {
  double L_star_ours = 0.0, L_star_mujoco = 0.0, t_star_ours = 0.0, t_star_mujoco = 0.0;
  double tip_diff_1s_m = 0.0, tip_diff_end_m = 0.0;
  long steps = 0;
};
// With `file`, MuJoCo runs that model file (contacts off) instead of our export.
TaskCheck check_task(const WhipTask& task, const Eigen::VectorXd& params, const MjcfFile* file = nullptr);

}  // namespace whip::mujoco
