// The whip task's observer (thesis ch. 7, 8): L*, the minimum over all steps of
// the tip-to-target distance (the state after step k has time k h), its step
// t*, and the closest approach between steps (L_star_continuous). It also calls
// the task's sample callback. It is run by the one checked run loop
// (integrators/run_loop.hpp), an output per step.
#pragma once
#include <array>
#include <functional>

#include <Eigen/Core>

#include "control/impedance.hpp"
#include "core/model.hpp"
#include "integrators/run_loop.hpp"

namespace whip {

struct TaskSample {
  double t;
  const Eigen::VectorXd& q;
  const Eigen::VectorXd& qd;
  const Eigen::VectorXd& phi;
  const Eigen::VectorXd& tau;
};
using TaskSampleFn = std::function<void(const TaskSample&)>;

class TaskMinimum final : public RunObserver {
 public:
  // `reach`: the tip's reach per joint (point_reach); `controller` gives the
  // samples' phi and tau; `sample` (optional) is called every `sample_every` steps.
  TaskMinimum(const Model& model, const Vec3& target, double h, const Eigen::VectorXd& reach,
              ImpedanceController& controller, const TaskSampleFn& sample, int sample_every);
  void observe(long k, const Integrator& state) override;

  double L_star = 0.0, t_star = 0.0;
  Vec3 tip_at_min = Vec3::Zero();
  // The closest approach between steps: the cubic through the tip positions of
  // the four steps around each interval next to the step minimum, minimised
  // over the interval (<= L_star). Call once the run is over.
  void continuous_minimum(double& L, double& t) const;

 private:
  void consider(long k, const Eigen::VectorXd& q);
  void remember(long k, const Eigen::VectorXd& q);
  void record(long k, const Integrator& state);

  const Model& model_;
  Vec3 target_;
  double h_;
  const Eigen::VectorXd& reach_;
  ImpedanceController& controller_;
  const TaskSampleFn& sample_;
  int sample_every_;
  // The tip moves at most sum_j reach_j |dq_j| between states, so a step whose
  // distance provably exceeds L* skips the exact tip (same result, less trig).
  // That bound holds for joint angles only: with direction nodes (nq != nv)
  // every step's tip is computed.
  bool can_skip_;
  Eigen::VectorXd q_exact_, tau_;
  double distance_exact_ = 0.0;
  std::array<Eigen::VectorXd, 3> ring_;    // the last three states, ring_[k % 3]
  std::array<Eigen::VectorXd, 5> around_;  // states k_min - 2 .. k_min + 2
  long k_min_ = 0, captured_after_ = 0;    // states after k_min captured so far (0..2)
};

}  // namespace whip
