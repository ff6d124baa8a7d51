#include "integrators/imex.hpp"

#include <cmath>

#include "core/error.hpp"
#include "dynamics/aba.hpp"

namespace whip {
namespace {
const double gamma_ars = (3.0 + std::sqrt(3.0)) / 6.0;  // ARS(2,3,3)
}  // namespace

ImexDamping::ImexDamping(System system, double h) : FixedStepIntegrator(std::move(system), h) {
  if (model().nq != model().nv)
    throw InputError("the imex scheme needs a hinge model: expected no direction nodes and no ball joint");
  armature_ = (h * gamma_ars) * model().damping;
  zero_ = Eigen::VectorXd::Zero(model().nv);
  tau_ = Q_ = r_ = V2_ = V3_ = F1_ = F2_ = F3_ = G2_ = G3_ = zero_;
}

StepStatus ImexDamping::explicit_part(double t, const Eigen::VectorXd& Q, const Eigen::VectorXd& V, Eigen::VectorXd& f,
                                      double* power) {
  system_.count_evaluation();
  const Eigen::VectorXd& tau = system_.torque(t, Q, V);
  if (power) *power = system_.input_power(t, Q, V, tau);
  tau_ = tau + model().damping.cwiseProduct(V);  // cancels the dampers' -B V inside ABA
  AbaOptions o;
  o.base_acceleration = system_.base_acceleration(t);
  if (aba(model(), system_.data(), Q, V, tau_, o) != Status::ok) return singular_at(t, system_.data().singular_joint);
  f = system_.data().qdd;
  return {};
}

StepStatus ImexDamping::implicit_stage(double t, const Eigen::VectorXd& Q, const Eigen::VectorXd& r,
                                       Eigen::VectorXd& V) {
  // (M + A) delta = -h gamma B r: ABA at zero velocity (no bias, no damping), gravity
  // cancelled by the base acceleration g, the springs by +K Q; the armature A = h gamma B.
  tau_ = model().stiffness.cwiseProduct(Q) - model().damping.cwiseProduct(r) * (h_ * gamma_ars);
  AbaOptions o;
  o.armature = &armature_;
  o.base_acceleration = model().gravity;
  if (aba(model(), system_.data(), Q, zero_, tau_, o) != Status::ok)
    return singular_at(t, system_.data().singular_joint);
  V = r + system_.data().qdd;
  return {};
}

StepStatus ImexDamping::do_step(double t, double /*t_next*/, double h) {
  const double g = gamma_ars, hg = h * gamma_ars;
  StepStatus s = explicit_part(t, q_, qd_, F1_, nullptr);  // stage 1: (q, qd)
  if (!s.ok()) return s;
  Q_ = q_ + (h * g) * qd_;  // stage 2
  r_ = qd_ + (h * g) * F1_;
  if (!(s = implicit_stage(t + g * h, Q_, r_, V2_)).ok()) return s;
  G2_ = (V2_ - r_) / hg;
  double P2 = 0.0, P3 = 0.0;
  if (!(s = explicit_part(t + g * h, Q_, V2_, F2_, &P2)).ok()) return s;
  Q_ = q_ + (h * (g - 1.0)) * qd_ + (h * 2.0 * (1.0 - g)) * V2_;  // stage 3
  r_ = qd_ + (h * (g - 1.0)) * F1_ + (h * 2.0 * (1.0 - g)) * F2_ + (h * (1.0 - 2.0 * g)) * G2_;
  if (!(s = implicit_stage(t + (1.0 - g) * h, Q_, r_, V3_)).ok()) return s;
  G3_ = (V3_ - r_) / hg;
  if (!(s = explicit_part(t + (1.0 - g) * h, Q_, V3_, F3_, &P3)).ok()) return s;
  q_ += (0.5 * h) * (V2_ + V3_);
  qd_ += (0.5 * h) * (F2_ + G2_ + F3_ + G3_);
  add_work(0.5 * h, P2 + P3, std::abs(P2) + std::abs(P3));
  return {};
}

}  // namespace whip
