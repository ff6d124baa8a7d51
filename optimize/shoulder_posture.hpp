// The spatial arm's two shoulders in the whip task (issue 37): the movement's
// postures are the thesis's angles J1-J4 with either shoulder; with the ball
// shoulder they become the ball's quaternion (core/ball_joint.hpp) and the
// elbow angle. And the angle shoulder's gimbal: at theta_2 = +-pi/2 the axes of
// J1 and J3 line up and their rates grow without bound, so a run that fails
// there is reported as the shoulder's failure, not a whip node's.
#pragma once
#include <string>

#include <Eigen/Core>

#include "core/error.hpp"
#include "core/model.hpp"
#include "integrators/run_loop.hpp"

namespace whip {

// Writes the arm posture phi (arm_dof angles) into q: the angles themselves, or
// with a ball shoulder the quaternion of R(J1, J2, J3) and the elbow angle.
void set_arm_posture(const Model& model, const Eigen::VectorXd& phi, Eigen::VectorXd& q);
// The last arm body's rotation (body -> world) at the posture phi.
Mat3 arm_end_rotation(const Model& model, const Eigen::VectorXd& phi);

// Watches an angle shoulder's theta_2 (J2) at every output for the gimbal.
class GimbalWatch final : public RunObserver {
 public:
  static constexpr double near = 0.1;     // |theta_2| within this of pi/2 [rad] counts as at the gimbal
  static constexpr double window = 0.01;  // a failure this soon after [s] is the gimbal's
  explicit GimbalWatch(const Model& model);
  void observe(long k, const Integrator& state) override;
  // Renames `failure` as the shoulder's ("shoulder J1/J3 aligned (θ₂ = …)") when it
  // came within `window` of theta_2 at the gimbal; true when it did.
  bool explain(NumericalFailure& failure) const;

 private:
  int iq_ = 1;  // theta_2 in q
  double closest_ = 1e300, closest_theta_ = 0.0, closest_t_ = -1e300;
};

}  // namespace whip
