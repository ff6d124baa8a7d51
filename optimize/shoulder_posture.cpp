#include "optimize/shoulder_posture.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/ball_joint.hpp"
#include "core/builders.hpp"
#include "core/constants.hpp"
#include "integrators/integrator.hpp"

namespace whip {

void set_arm_posture(const Model& model, const Eigen::VectorXd& phi, Eigen::VectorXd& q) {
  const int arm = model.summary.arm_dof;
  if (!model.summary.ball_shoulder) {
    q.head(arm) = phi;
    return;
  }
  q.segment<4>(0) = rotation_quaternion(shoulder_rotation(phi.head<3>()));  // the ball's Q at q[0..3]
  q[model.joint[static_cast<std::size_t>(arm - 1)].iq] = phi[3];
}

Mat3 arm_end_rotation(const Model& model, const Eigen::VectorXd& phi) {
  const int last = model.summary.arm_bodies.back();
  if (model.summary.ball_shoulder)  // the ball reproduces J1-J3's rotation, then the elbow
    return shoulder_rotation(phi.head<3>()) * axis_rotation(model.axis[last], phi[3]);
  Mat3 R = Mat3::Identity();
  for (int j = last; j >= 0; j = model.parent[j]) R = axis_rotation(model.axis[j], phi[j]) * R;
  return R;
}

GimbalWatch::GimbalWatch(const Model& model) : iq_(model.joint[1].iq) {}

void GimbalWatch::observe(long, const Integrator& state) {
  const double theta = state.q()[iq_];
  const double d = std::abs(std::abs(theta) - pi / 2);
  const double t = state.time();
  if (d < near && (d < closest_ || t - closest_t_ > window)) {
    closest_ = d;
    closest_theta_ = theta;
    closest_t_ = t;
  }
}

bool GimbalWatch::explain(NumericalFailure& failure) const {
  if (!(failure.time - closest_t_ <= window)) return false;
  failure.message = fmt::format("shoulder J1/J3 aligned (θ₂ = {:+.6f} rad, {:.4f} rad from {}π/2, at t = {:.4f} s): "
                                "the run failed at t = {:.4f} s ({})",
                                closest_theta_, closest_, closest_theta_ < 0.0 ? "−" : "+", closest_t_, failure.time,
                                failure.cause);
  failure.joint = "shoulder J1/J3";
  return true;
}

}  // namespace whip
