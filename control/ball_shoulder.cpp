#include "control/ball_shoulder.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/ball_joint.hpp"
#include "core/builders.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"

namespace whip {

Mat3 shoulder_rate_jacobian(const Vec3& angles) {
  // w_world = a1 th1' + R1 a2 th2' + R1 R2 a3 th3'; w_b = R^T w_world.
  const Mat3 R2 = axis_rotation(shoulder_axis(1), angles[1]);
  const Mat3 R3 = axis_rotation(shoulder_axis(2), angles[2]);
  Mat3 E;
  E.col(0) = (R2 * R3).transpose() * shoulder_axis(0);
  E.col(1) = R3.transpose() * shoulder_axis(1);
  E.col(2) = shoulder_axis(2);
  return E;
}

Vec3 ball_reference_angles() { return Vec3::Zero(); }

namespace {

// The rotation vector xi of `relative` = R_i^T R_f (exp(xi) = relative) that turns the same way as the angle
// movement a_i -> a_f: of the branches log + 2 pi k n (n its axis), the nearest to the angle path's turn, the
// integral of its angular velocity in R_i's frame. The thesis's movements turn J1 by up to 0.9 pi + pi/2 > pi,
// which the shortest rotation (|log| <= pi) would take the other way round.
Vec3 same_sense_log(const Mat3& R_i, const Mat3& relative, const Vec3& a_i, const Vec3& a_f) {
  constexpr int pieces = 256;
  Vec3 turn = Vec3::Zero();
  const Vec3 delta = a_f - a_i;
  for (int k = 0; k < pieces; ++k) {  // midpoint rule for the integral of R_i^T R(a) E(a) da
    const Vec3 a = a_i + ((k + 0.5) / pieces) * delta;
    turn += R_i.transpose() * shoulder_rotation(a) * (shoulder_rate_jacobian(a) * (delta / pieces));
  }
  const Vec3 log = rotation_log(relative);
  const double angle = log.norm();
  const Vec3 axis = angle > 1e-12 ? Vec3(log / angle) : (turn.norm() > 1e-12 ? Vec3(turn.normalized()) : Vec3::Zero());
  Vec3 best = log;
  for (int k = -2; k <= 2; ++k) {
    const Vec3 candidate = log + (2.0 * pi * k) * axis;
    if ((candidate - turn).norm() < (best - turn).norm()) best = candidate;
  }
  return best;
}

}  // namespace

BallShoulderGains BallShoulderGains::matched(const ImpedanceGains& angle_gains, const Vec3& reference) {
  angle_gains.validate(4);
  const Mat3 E = shoulder_rate_jacobian(reference);
  const double det = E.determinant();  // cos(theta_2) up to sign
  if (!(std::abs(det) > 1e-6))
    throw InputError(fmt::format("ball shoulder gains: the reference posture theta_2 = {:+.6f} is at the shoulder "
                                 "angles' gimbal (|det E| = {:.3g}): expected one away from +-pi/2",
                                 reference[1], std::abs(det)));
  Mat4 P = Mat4::Identity();  // thetad = P (w_b, thetad_4) to first order about the reference
  P.topLeftCorner<3, 3>() = E.inverse();
  BallShoulderGains g;
  g.K = P.transpose() * angle_gains.K * P;  // tau_b = E^-T tau_theta: the power w_b . tau_b = thetad . tau_theta
  g.B = P.transpose() * angle_gains.B * P;
  return g;
}

Vec4d ball_shoulder_torque(const BallShoulderGains& gains, const BallArmState& arm, const BallArmState& zero_torque) {
  const Mat3 relative = arm.R.transpose() * zero_torque.R;  // R^T R0
  Vec4d position, velocity;
  position.head<3>() = rotation_log(relative);
  position[3] = zero_torque.elbow - arm.elbow;
  velocity.head<3>() = relative * zero_torque.w - arm.w;  // both rates in R's body frame
  velocity[3] = zero_torque.elbow_rate - arm.elbow_rate;
  return gains.K * position + gains.B * velocity;  // eq. 8.1 on SO(3)
}

BallZeroTorque::BallZeroTorque(const ZeroTorqueTrajectory& angles) {
  if (angles.dim() != 4 || angles.submovements().size() != 1 || !angles.oscillations().empty())
    throw InputError(fmt::format("the ball shoulder's zero-torque trajectory is one discrete movement of the 4 arm "
                                 "angles: got {} coordinates, {} submovements and {} oscillations (expected the "
                                 "single movement family)",
                                 angles.dim(), angles.submovements().size(), angles.oscillations().size()));
  const Submovement& s = angles.submovements().front();
  const Eigen::VectorXd& initial = angles.initial();
  const Vec3 a_i = initial.head<3>();
  const Vec3 a_f = a_i + s.displacement.head<3>();
  R_i_ = shoulder_rotation(a_i);
  xi_ = same_sense_log(R_i_, R_i_.transpose() * shoulder_rotation(a_f), a_i, a_f);
  elbow_i_ = initial[3];
  elbow_delta_ = s.displacement[3];
  start_ = s.start;
  duration_ = s.duration;
}

void BallZeroTorque::evaluate(double t, BallArmState& out) const {
  const double u = (t - start_) / duration_;
  const double s = min_jerk_position(u), sd = min_jerk_velocity(u) / duration_;  // eq. 8.3's profile
  out.R = R_i_ * rotation_exp(s * xi_);
  out.w = sd * xi_;
  out.elbow = elbow_i_ + s * elbow_delta_;
  out.elbow_rate = sd * elbow_delta_;
}

}  // namespace whip
