// Eq. 8.1 on SO(3) for the ball shoulder (issue 37). The spatial arm's state is
// the upper arm's rotation R (a unit quaternion), its body angular velocity w,
// and the elbow angle theta_4; the zero-torque trajectory is a rotation R0(t)
// with body rate w0(t) and the elbow's phi_4(t). The torques on the ball's
// three body rates and the elbow are
//
//   tau = K_b [log(R^T R0); phi_4 - theta_4] + B_b [R^T R0 w0 - w; phid_4 - thetad_4]   (eq. 8.1 on SO(3))
//
// with no angles: log(R^T R0) is the rotation from R to R0 in R's body frame.
// K_b and B_b are eq. 8.1's K and B (eq. 8.2, B = 0.05 K) carried to body
// rates at a constant reference posture theta_r: with w = E(theta) thetad_s
// (E the angle-rate Jacobian of J1-J3) and P = diag(E(theta_r)^-1, 1),
// K_b = P^T K P, B_b = P^T B P. At theta_r the law equals eq. 8.1 to first
// order in the deviations; E itself is singular at theta_2 = +-pi/2, a
// constant K_b is not (docs/spatial-task.md says which theta_r and why).
//
// The zero-torque rotation is a minimum-jerk interpolation on SO(3) between
// the rotations of the thesis's phi_i and phi_f (eq. 8.3 on SO(3)):
//   R0(t) = R_i exp(s(u) xi),  exp(xi) = R_i^T R_f,  w0 = (ds/du / D) xi,  u = (t - t0) / D,
// xi the branch of the log (|log| + 2 pi k along its axis) nearest the angle
// movement's own turn, so that R0 turns the same way round as phi_i -> phi_f
// (the thesis's J1 turns by more than pi: the shortest rotation would reverse it).
#pragma once
#include <Eigen/Core>

#include "control/impedance_gains.hpp"
#include "control/min_jerk.hpp"
#include "core/spatial.hpp"

namespace whip {

using Mat4 = Eigen::Matrix4d;
using Vec4d = Eigen::Vector4d;

// The angle-rate Jacobian of J1-J3 in body coordinates: w_b = E(theta) thetad (singular at theta_2 = +-pi/2).
Mat3 shoulder_rate_jacobian(const Vec3& angles);

// The reference posture of the body-frame gains: J1 = J2 = J3 = 0, the elbow's irrelevant.
Vec3 ball_reference_angles();

struct BallShoulderGains {
  Mat4 K, B;  // on (w_b, thetad_4)
  // eq. 8.1's 4x4 K and B carried to body rates at the shoulder angles `reference` (E(reference) regular).
  static BallShoulderGains matched(const ImpedanceGains& angle_gains, const Vec3& reference = ball_reference_angles());
};

// The state of the arm or of its zero-torque trajectory, in the ball's terms.
struct BallArmState {
  Mat3 R = Mat3::Identity();  // upper arm rotation (body -> world)
  Vec3 w = Vec3::Zero();      // its body angular velocity
  double elbow = 0.0, elbow_rate = 0.0;
};

// The torques (ball's three body rates, then the elbow) of eq. 8.1 on SO(3), without gravity compensation.
Vec4d ball_shoulder_torque(const BallShoulderGains& gains, const BallArmState& arm, const BallArmState& zero_torque);

// The SO(3) minimum-jerk zero-torque trajectory of one discrete movement.
class BallZeroTorque {
 public:
  BallZeroTorque() = default;
  // From the angle trajectory of one discrete movement (one submovement, no oscillation; else InputError).
  explicit BallZeroTorque(const ZeroTorqueTrajectory& angles);
  // R0(t), w0(t) and the elbow's phi_4, phid_4. Allocates nothing.
  void evaluate(double t, BallArmState& out) const;

 private:
  Mat3 R_i_ = Mat3::Identity();
  Vec3 xi_ = Vec3::Zero();
  double elbow_i_ = 0.0, elbow_delta_ = 0.0, start_ = 0.0, duration_ = 1.0;
};

}  // namespace whip
