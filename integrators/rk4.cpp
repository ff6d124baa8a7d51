#include "integrators/rk4.hpp"

#include "dynamics/configuration.hpp"

namespace whip {

Rk4::Rk4(System system, double h) : FixedStepIntegrator(std::move(system), h) {
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(system_.nv());
  qd2_ = qd3_ = qd4_ = a1_ = a2_ = a3_ = a4_ = z;
  q2_ = q3_ = q4_ = Eigen::VectorXd::Zero(model().nq);
  if (model().has_rotations()) r1_ = r2_ = r3_ = r4_ = q2_;
}

const Eigen::VectorXd& Rk4::rate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& out) {
  if (!model().has_rotations()) return qd;
  configuration_rate(model(), q, qd, out);
  return out;
}

StepStatus Rk4::stage(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& a,
                      double* power) {
  if (system_.acceleration(t, q, qd) != Status::ok) return singular_at(t, system_.data().singular_joint);
  a = system_.data().qdd;
  *power = system_.input_power(t, q, qd, system_.tau());
  return {};
}

StepStatus Rk4::do_step(double t, double t_next, double h) {
  const double tm = t + 0.5 * h;
  double P1 = 0.0, P2 = 0.0, P3 = 0.0, P4 = 0.0;
  StepStatus s = stage(t, q_, qd_, a1_, &P1);
  if (!s.ok()) return s;
  const Eigen::VectorXd& k1 = rate(q_, qd_, r1_);
  q2_ = q_ + 0.5 * h * k1;
  qd2_ = qd_ + 0.5 * h * a1_;
  if (!(s = stage(tm, q2_, qd2_, a2_, &P2)).ok()) return s;
  const Eigen::VectorXd& k2 = rate(q2_, qd2_, r2_);
  q3_ = q_ + 0.5 * h * k2;
  qd3_ = qd_ + 0.5 * h * a2_;
  if (!(s = stage(tm, q3_, qd3_, a3_, &P3)).ok()) return s;
  const Eigen::VectorXd& k3 = rate(q3_, qd3_, r3_);
  q4_ = q_ + h * k3;
  qd4_ = qd_ + h * a3_;
  if (!(s = stage(t_next, q4_, qd4_, a4_, &P4)).ok()) return s;
  const Eigen::VectorXd& k4 = rate(q4_, qd4_, r4_);
  q_ += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  qd_ += (h / 6.0) * (a1_ + 2.0 * a2_ + 2.0 * a3_ + a4_);
  if (model().has_rotations()) normalize_configuration(model(), q_);
  add_work(h / 6.0, P1 + 2.0 * P2 + 2.0 * P3 + P4,
           std::abs(P1) + 2.0 * std::abs(P2) + 2.0 * std::abs(P3) + std::abs(P4));
  return {};
}

}  // namespace whip
