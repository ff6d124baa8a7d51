#include "integrators/symplectic.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.hpp"

#include "dynamics/crba.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/rnea.hpp"
#include "integrators/lagrangian.hpp"

namespace whip {

Symplectic::Symplectic(System system, double h)
    : FixedStepIntegrator(std::move(system), h), ldlt_(system_.nv()), ldlt_mass_(system_.nv()) {
  if (!vector_configuration(model()))
    throw InputError(fmt::format(
        "integrator symplectic: the model has {}, whose configuration is no vector of angles; the variational "
        "scheme needs nq = nv: expected semi-implicit-euler, rk4 or cvode",
        joint_kinds_text(model())));
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(system_.nv());
  p_ = delta_ = d1_ = d2_ = qm_ = v_ = pm_ = dT_ = F_ = R_ = dx_ = cq_ = cp_ = z;
  J_ = Eigen::MatrixXd::Zero(system_.nv(), system_.nv());
}

void Symplectic::reset(double t0, const VectorRef& q, const VectorRef& qd) {
  FixedStepIntegrator::reset(t0, q, qd);
  momentum_and_kinetic_gradient(model(), system_.data(), q_, qd_, p_, dT_);  // p = M(q) qd
  v_ = qd_;
  cq_.setZero();
  cp_.setZero();
  history_ = 0;
  jacobian_age_ = -1;
  iterations_ = factorizations_ = 0;
}

IntegratorStats Symplectic::stats() const {
  IntegratorStats s = Integrator::stats();
  s.newton_iterations = iterations_;
  s.factorizations = factorizations_;
  return s;
}

void Symplectic::evaluate(double t_mid, double h) {
  const Model& m = model();
  Data& data = system_.data();
  qm_ = q_ + 0.5 * delta_;
  v_ = delta_ / h;
  momentum_and_kinetic_gradient(m, data, qm_, v_, pm_, dT_);
  const Eigen::VectorXd& dV = rnea(m, data, qm_, data.zeros, data.zeros, system_.base_acceleration(t_mid));
  F_ = dT_ - dV;
  F_ += system_.torque(t_mid, qm_, v_);
  F_.array() -= m.damping.array() * v_.array();
  R_ = pm_ - 0.5 * h * F_ - p_;
  system_.count_evaluation();
}

bool Symplectic::factor(double h) {
  const Model& m = model();
  J_ = crba(m, system_.data(), qm_) / h;
  J_.diagonal() += 0.5 * m.damping + 0.25 * h * m.stiffness;
  ldlt_.compute(J_);
  ++factorizations_;
  jacobian_age_ = 0;
  // The ABA pivot threshold (Model::singular_pivot_ratio m_i l_i^2), scaled like J.
  const double floor = Model::singular_pivot_ratio * *std::min_element(m.pivot_scale.begin(), m.pivot_scale.end()) / h;
  return ldlt_.info() == Eigen::Success && ldlt_.vectorD().minCoeff() > floor;
}

void Symplectic::compensated_add(Eigen::VectorXd& x, const Eigen::VectorXd& dx, Eigen::VectorXd& c) {
  for (Eigen::Index i = 0; i < x.size(); ++i) {  // Kahan: c holds the low-order bits lost so far
    const double y = dx[i] - c[i];
    const double t = x[i] + y;
    c[i] = (t - x[i]) - y;
    x[i] = t;
  }
}

StepStatus Symplectic::singular(double t) {
  if (system_.acceleration(t, qm_, v_) == Status::singular)  // ABA names the joint
    return singular_at(t, system_.data().singular_joint);
  return failure(StepCode::singular, t, "singular mass matrix in the Newton solve");
}

StepStatus Symplectic::do_step(double t, double /*t_next*/, double h) {
  const double t_mid = t + 0.5 * h;
  if (history_ >= 2)  // linear extrapolation of the increments
    delta_ = 2.0 * d1_ - d2_;
  else if (history_ == 1)
    delta_ = d1_;
  else
    delta_ = h * qd_;
  bool refactor = jacobian_age_ < 0 || jacobian_age_ >= 16;
  double previous = 0.0;
  bool converged = false;
  for (int it = 0; it < max_newton_iterations; ++it) {
    evaluate(t_mid, h);
    if (refactor) {
      if (!factor(h)) return singular(t);
      refactor = false;
    }
    dx_ = ldlt_.solve(R_);
    ++iterations_;
    const double size = delta_.cwiseAbs().maxCoeff();
    const double norm = dx_.cwiseAbs().maxCoeff();
    if (!std::isfinite(norm)) break;
    if (norm <= newton_rtol * size || (it >= 1 && norm > 0.5 * previous && norm <= 1e-8 * size)) {
      converged = true;
      break;
    }
    if (it >= 1 && norm > 0.1 * previous) refactor = true;  // slow: the matrix is stale
    delta_ -= dx_;
    previous = norm;
  }
  if (!converged) return failure(StepCode::solver_failure, t, "Newton did not converge");
  ++jacobian_age_;
  add_work(h, system_.input_power(t_mid, qm_, v_, system_.tau()));
  compensated_add(q_, delta_, cq_);  // compensated summation: no round-off drift
  dx_ = h * F_;
  compensated_add(p_, dx_, cp_);
  d2_ = d1_;
  d1_ = delta_;
  ++history_;
  return {};
}

void Symplectic::sync_state() {
  ldlt_mass_.compute(crba(model(), system_.data(), q_));
  qd_ = ldlt_mass_.solve(p_);
}

}  // namespace whip
