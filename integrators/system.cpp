#include "integrators/system.hpp"

#include "integrators/lagrangian.hpp"

namespace whip {

System::System(const Model& model, Inputs inputs)
    : model_(&model), inputs_(std::move(inputs)), data_(model), tau_(Eigen::VectorXd::Zero(model.nv)) {
  if (inputs_.contacts) contacts_.emplace(model, inputs_.contacts), tau_contact_.setZero(model.nv);
}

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
  if (contacts_) {  // MuJoCo's qacc from the smooth one; then Euler's implicit damping on tau + J^T f
    const Status st = contacts_->solve(*model_, data_, q, qd, tau_, options.base_acceleration);
    if (st != Status::ok) return st;
    tau_contact_ = tau_ + contacts_->qfrc();
    return aba(*model_, data_, q, qd, tau_contact_, options);
  }
  return aba(*model_, data_, q, qd, tau_, options);
}

double System::input_power(double t, const VectorRef& q, const VectorRef& qd, const VectorRef& tau) {
  double power = tau.dot(qd) - (model_->damping.array() * qd.array().square()).sum();
  if (contacts_) power += contacts_->qfrc().dot(qd);  // the contacts' (dissipative) power
  const Vec3 a = base_acceleration(t);
  if (!a.isZero()) power -= a.dot(relative_linear_momentum(*model_, data_, q, qd));
  return power;
}

}  // namespace whip
