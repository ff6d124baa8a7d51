// Joint-space impedance control of the arm (eq. 7.1 / 8.1):
//   tau = K (phi - theta) + B (phid - thetad) + tau_G
// with phi the zero-torque trajectory. Before `activation_time` only tau_G acts.
// Whip joints get no torque. A control law is a function of (t, q, qd).
// With a ball shoulder (model.summary.ball_shoulder) the law is eq. 8.1 on
// SO(3) (control/ball_shoulder.hpp): the angle trajectory's phi_i, phi_f give
// the zero-torque rotations, K and B are matched to body rates.
#pragma once
#include <Eigen/Core>

#include "control/ball_shoulder.hpp"
#include "control/gravity_compensation.hpp"
#include "control/impedance_gains.hpp"
#include "control/min_jerk.hpp"
#include "core/data.hpp"
#include "core/model.hpp"

namespace whip {

class ImpedanceController {
 public:
  ImpedanceController(const Model& model, ImpedanceGains gains, ZeroTorqueTrajectory trajectory,
                      double activation_time);
  // tau (size nv) for state (q, qd) at time t. Allocates nothing.
  void operator()(double t, const VectorRef& q, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau);

  const ZeroTorqueTrajectory& trajectory() const { return trajectory_; }
  // The last evaluated zero-torque posture and velocity: the arm_dof angles, or
  // with a ball shoulder phi() is the zero-torque rotation's quaternion (w, x, y, z)
  // and the elbow (q's layout) and phid() the angle trajectory's rates.
  const Eigen::VectorXd& phi() const { return ball_ ? ball_phi_ : phi_; }
  const Eigen::VectorXd& phid() const { return phid_; }
  // With a ball shoulder: the last evaluated zero-torque rotation and elbow.
  bool ball_shoulder() const { return ball_; }
  const BallArmState& ball_zero_torque() const { return ball_zero_; }

 private:
  const Model* model_;
  Data data_;
  GravityCompensation gravity_;
  ImpedanceGains gains_;
  ZeroTorqueTrajectory trajectory_;
  double activation_time_;
  int arm_dof_;
  Eigen::VectorXd phi_, phid_, tau_g_, error_;
  bool ball_ = false;
  int elbow_iq_ = 0;
  BallShoulderGains ball_gains_{};
  BallZeroTorque ball_trajectory_;
  BallArmState ball_arm_, ball_zero_;
  Eigen::VectorXd ball_phi_;  // (Q of R0, phi_4)
};

}  // namespace whip
