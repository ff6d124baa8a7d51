// Zero-torque trajectories: sums of rest-to-rest minimum-jerk submovements
// (eq. 2.2 with the minimum-jerk profile of eq. 7.5 / B.18), optionally with
// windowed oscillations superimposed (control/windowed_oscillation.hpp, §9.2).
#pragma once
#include <vector>

#include <Eigen/Core>

#include "control/windowed_oscillation.hpp"

namespace whip {

// s(u) = 10u^3 - 15u^4 + 6u^5 on [0, 1] (eq. B.18), held at 0 before and 1 after.
double min_jerk_position(double u);
double min_jerk_velocity(double u);  // ds/du

struct Submovement {
  Eigen::VectorXd displacement;  // x_f - x_i per coordinate
  double start = 0.0;            // b_k
  double duration = 1.0;         // d_k (> 0)
};

class ZeroTorqueTrajectory {
 public:
  ZeroTorqueTrajectory() = default;
  ZeroTorqueTrajectory(Eigen::VectorXd initial, std::vector<Submovement> submovements,
                       std::vector<WindowedOscillation> oscillations = {});
  // One discrete movement from phi_i to phi_f, starting at t0 and lasting D (eq. 7.5).
  static ZeroTorqueTrajectory discrete(const Eigen::VectorXd& initial, const Eigen::VectorXd& final, double t0,
                                       double duration);

  // phi(t) and dphi/dt(t); phi and phid must have size dim(). Allocates nothing.
  void evaluate(double t, Eigen::Ref<Eigen::VectorXd> phi, Eigen::Ref<Eigen::VectorXd> phid) const;
  int dim() const { return static_cast<int>(initial_.size()); }
  const Eigen::VectorXd& initial() const { return initial_; }
  const std::vector<Submovement>& submovements() const { return submovements_; }
  const std::vector<WindowedOscillation>& oscillations() const { return oscillations_; }
  // Start and end times of every submovement and window: the kinks an adaptive solver must not step over.
  std::vector<double> breakpoints() const;

 private:
  Eigen::VectorXd initial_;
  std::vector<Submovement> submovements_;
  std::vector<WindowedOscillation> oscillations_;
};

}  // namespace whip
