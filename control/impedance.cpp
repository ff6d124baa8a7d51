#include "control/impedance.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/ball_joint.hpp"
#include "core/error.hpp"

namespace whip {

ImpedanceGains ImpedanceGains::planar() {
  ImpedanceGains g;
  g.K.resize(2, 2);
  g.K << 29.50, 14.30, 14.30, 39.30;  // eq. 7.2
  g.B = 0.1 * g.K;
  return g;
}

ImpedanceGains ImpedanceGains::planar_wrist(double k_wrist) {
  if (!std::isfinite(k_wrist) || k_wrist < 0.0)
    throw InputError(fmt::format("wrist stiffness {}: expected a finite number >= 0", k_wrist));
  ImpedanceGains g;
  g.K = Eigen::MatrixXd::Zero(3, 3);
  g.K.topLeftCorner(2, 2) = planar().K;
  g.K(2, 2) = k_wrist;
  g.B = 0.1 * g.K;  // as eq. 7.2's B = 0.1 K
  return g;
}

ImpedanceGains ImpedanceGains::spatial() {
  ImpedanceGains g;
  g.K.resize(4, 4);
  g.K << 17.4, 4.7, -1.9, 8.4,  // eq. 8.2
      9.0, 33.0, 4.4, 0.0,      //
      -13.6, 3.0, 27.7, 0.0,    //
      8.4, 0.0, 0.0, 23.2;
  g.B = 0.05 * g.K;
  return g;
}

void ImpedanceGains::validate(int arm_dof) const {
  if (K.rows() != arm_dof || K.cols() != arm_dof || B.rows() != arm_dof || B.cols() != arm_dof)
    throw InputError(fmt::format("impedance K is {}x{} and B is {}x{}: expected {}x{} for this arm", K.rows(), K.cols(),
                                 B.rows(), B.cols(), arm_dof, arm_dof));
  if (!K.allFinite() || !B.allFinite()) throw InputError("impedance K or B holds a non-finite value: expected finite numbers");
}

ImpedanceController::ImpedanceController(const Model& model, ImpedanceGains gains, ZeroTorqueTrajectory trajectory,
                                         double activation_time)
    : model_(&model),
      data_(model),
      gravity_(model),
      gains_(std::move(gains)),
      trajectory_(std::move(trajectory)),
      activation_time_(activation_time),
      arm_dof_(model.summary.arm_dof) {
  gains_.validate(arm_dof_);
  if (trajectory_.dim() != arm_dof_)
    throw InputError(fmt::format("zero-torque trajectory has {} coordinates: expected {} (the arm's DOF)",
                                 trajectory_.dim(), arm_dof_));
  phi_ = trajectory_.initial();
  phid_ = Eigen::VectorXd::Zero(arm_dof_);
  tau_g_ = Eigen::VectorXd::Zero(arm_dof_);
  error_ = Eigen::VectorXd::Zero(arm_dof_);
  ball_ = model.summary.ball_shoulder;
  if (ball_) {
    ball_gains_ = BallShoulderGains::matched(gains_);
    ball_trajectory_ = BallZeroTorque(trajectory_);
    ball_phi_ = Eigen::VectorXd::Zero(5);
    ball_trajectory_.evaluate(0.0, ball_zero_);
    elbow_iq_ = model.joint[static_cast<std::size_t>(arm_dof_ - 1)].iq;
  }
}

void ImpedanceController::operator()(double t, const VectorRef& q, const VectorRef& qd,
                                     Eigen::Ref<Eigen::VectorXd> tau) {
  tau.setZero();
  gravity_.compute(*model_, data_, q, tau_g_);
  trajectory_.evaluate(t, phi_, phid_);
  auto arm = tau.head(arm_dof_);
  arm = tau_g_;
  if (ball_) {
    ball_trajectory_.evaluate(t, ball_zero_);
    ball_phi_.head<4>() = rotation_quaternion(ball_zero_.R);
    ball_phi_[4] = ball_zero_.elbow;
  }
  if (t < activation_time_) return;
  if (ball_) {  // eq. 8.1 on SO(3): the ball's Q at q[0..3], its body rates at qd[0..2]
    ball_arm_.R = quaternion_rotation(q.data());
    ball_arm_.w = qd.head<3>();
    ball_arm_.elbow = q[elbow_iq_];
    ball_arm_.elbow_rate = qd[3];
    arm += ball_shoulder_torque(ball_gains_, ball_arm_, ball_zero_);
    return;
  }
  error_ = phi_ - q.head(arm_dof_);
  arm.noalias() += gains_.K * error_;
  error_ = phid_ - qd.head(arm_dof_);
  arm.noalias() += gains_.B * error_;
}

}  // namespace whip
