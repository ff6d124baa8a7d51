// The tip-speed objective (issue 19): the largest |v_tip| over the whip task's
// steps, and the observer that measures it. v_tip = J_tip(q) qd, J_tip the
// tip's translational Jacobian (dynamics/jacobian.hpp). The run loop's
// divergence policy (integrators/run_loop.hpp: |qd| bound, energy balance)
// decides whether a run counts; a speed from a failed run is never reported
// (WhipTask::evaluate returns the failed evaluation instead).
#pragma once
#include <Eigen/Core>

#include "core/data.hpp"
#include "core/model.hpp"
#include "dynamics/jacobian.hpp"
#include "integrators/run_loop.hpp"
#include "optimize/objective_kind.hpp"

namespace whip {

// The whip tip's world velocity at (q, qd), from the body velocities
// (RBDA eq. 5.7): an independent path from TipSpeedMaximum's Jacobian. Fills `data`.
Vec3 tip_velocity(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qd);

class TipSpeedMaximum final : public RunObserver {
 public:
  TipSpeedMaximum(const Model& model, double h);
  void observe(long k, const Integrator& state) override;
  double speed_max = 0.0;  // max_k |v_tip(k h)| [m/s]
  double t_max = 0.0;      // its time (the state after step k has time k h)

 private:
  const Model& model_;
  double h_;
  Data data_;
  PointJacobian J_;
  Vec3 v_ = Vec3::Zero();
};

// Forwards each output to two observers (the task's L* and tip speed).
class ObserverPair final : public RunObserver {
 public:
  ObserverPair(RunObserver& first, RunObserver& second) : first_(first), second_(second) {}
  void observe(long k, const Integrator& state) override {
    first_.observe(k, state);
    second_.observe(k, state);
  }
  bool records() const override { return first_.records() || second_.records(); }

 private:
  RunObserver& first_;
  RunObserver& second_;
};

}  // namespace whip
