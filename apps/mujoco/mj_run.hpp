// MuJoCo's side of a head-to-head run: the same model, torques and initial
// state, stepped by mj_step (Euler at h: implicit joint damping in 2.2).
#pragma once
#include <optional>

#include "apps/mujoco/mj_whip.hpp"
#include "integrators/inputs.hpp"
#include "apps/studies/engine_timing.hpp"

namespace whip::mujoco {

class MujocoRun final : public Stepper {
 public:
  // `torque` may be empty (no applied torque). The energy flag starts off.
  // exact_inertia = false keeps the 1e-12 placeholders (see MjWhip).
  MujocoRun(const Model& model, double h, Eigen::VectorXd q0, TorqueFn torque = {},
            std::optional<Vec3> target = std::nullopt, bool exact_inertia = true);
  // A loaded model (MjWhip(MjcfFile) for a model file), run at step h with MuJoCo's Euler.
  MujocoRun(MjWhip mj, double h, Eigen::VectorXd q0, TorqueFn torque = {});
  void restart() override;
  // Each step: tau(t_k + 1e-9 h, q_k, qd_k) into qfrc_applied (the time at which
  // our integrator evaluates a step's inputs, System::input_time), then mj_step.
  void run(long steps) override;
  void step();
  long step_index() const { return k_; }
  MjWhip& mj() { return mj_; }

 private:
  MjWhip mj_;
  double h_;
  Eigen::VectorXd q0_, q_, qd_, tau_;
  TorqueFn torque_;
  long k_ = 0;
};

}  // namespace whip::mujoco
