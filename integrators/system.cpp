#include "integrators/system.hpp"

#include "integrators/lagrangian.hpp"

namespace whip {

System::System(const Model& model, Inputs inputs)
    : model_(&model), inputs_(std::move(inputs)), data_(model), tau_(Eigen::VectorXd::Zero(model.nv)) {}

Vec3 System::base_acceleration(double t) const {
  if (!inputs_.base) return Vec3::Zero();
  const int side = t <= lo_ ? 1 : (t >= hi_ ? -1 : 0);
  return inputs_.base->acceleration(input_time(t), side);
}

const Eigen::VectorXd& System::torque(double t, const VectorRef& q, const VectorRef& qd) {
  if (inputs_.torque) {
    inputs_.torque(input_time(t), q, qd, tau_);
  } else {
    tau_.setZero();
  }
  return tau_;
}

Status System::acceleration(double t, const VectorRef& q, const VectorRef& qd, const Eigen::VectorXd* armature) {
  ++evaluations_;
  torque(t, q, qd);
  AbaOptions options;
  options.armature = armature;
  options.base_acceleration = base_acceleration(t);
  return aba(*model_, data_, q, qd, tau_, options);
}

double System::input_power(double t, const VectorRef& q, const VectorRef& qd, const VectorRef& tau) {
  double power = tau.dot(qd) - (model_->damping.array() * qd.array().square()).sum();
  const Vec3 a = base_acceleration(t);
  if (!a.isZero()) power -= a.dot(relative_linear_momentum(*model_, data_, q, qd));
  return power;
}

}  // namespace whip
