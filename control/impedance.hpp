// Joint-space impedance control of the arm (eq. 7.1 / 8.1):
//   tau = K (phi - theta) + B (phid - thetad) + tau_G
// with phi the zero-torque trajectory. Before `activation_time` only tau_G acts.
// Whip joints get no torque. A control law is a function of (t, q, qd).
#pragma once
#include <Eigen/Core>

#include "control/gravity_compensation.hpp"
#include "control/min_jerk.hpp"
#include "core/data.hpp"
#include "core/model.hpp"

namespace whip {

// The wrist's flexion-extension stiffness [N m/rad] of the planar-wrist arm
// (docs/wrist.md: the smaller of the two directions of the human wrist's
// measured passive stiffness; flexion-extension is the less stiff one).
constexpr double wrist_stiffness = 1.21;

struct ImpedanceGains {
  Eigen::MatrixXd K, B;
  static ImpedanceGains planar();   // eq. 7.2, B = 0.1 K
  static ImpedanceGains spatial();  // eq. 8.2, B = 0.05 K
  // eq. 7.2 and the wrist: K = [[K_7.2, 0], [0, k_w]], B = 0.1 K (no coupling given, so none).
  static ImpedanceGains planar_wrist(double k_wrist = wrist_stiffness);
  void validate(int arm_dof) const;
};

class ImpedanceController {
 public:
  ImpedanceController(const Model& model, ImpedanceGains gains, ZeroTorqueTrajectory trajectory,
                      double activation_time);
  // tau (size nv) for state (q, qd) at time t. Allocates nothing.
  void operator()(double t, const VectorRef& q, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau);

  const ZeroTorqueTrajectory& trajectory() const { return trajectory_; }
  // The last evaluated zero-torque posture and velocity.
  const Eigen::VectorXd& phi() const { return phi_; }
  const Eigen::VectorXd& phid() const { return phid_; }

 private:
  const Model* model_;
  Data data_;
  GravityCompensation gravity_;
  ImpedanceGains gains_;
  ZeroTorqueTrajectory trajectory_;
  double activation_time_;
  int arm_dof_;
  Eigen::VectorXd phi_, phid_, tau_g_, error_;
};

}  // namespace whip
