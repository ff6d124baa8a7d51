// A variational integrator (Marsden & West 2001): the midpoint discrete
// Lagrangian L_d(q0, q1) = h L((q0 + q1)/2, (q1 - q0)/h) with the forces
// Q = tau - B qd applied by the discrete Lagrange-d'Alembert principle,
// F^- = F^+ = h/2 Q(t_mid, q_mid, v). In position-momentum form one step is
//   p0 = M(qm) v - h/2 (dT/dq(qm, v) - dV/dq(qm) + Q)      solved for q1 by Newton,
//   p1 = p0 + h (dT/dq(qm, v) - dV/dq(qm) + Q),             qm = (q0 + q1)/2, v = (q1 - q0)/h.
// It is symplectic and symmetric (second order); for conservative systems the
// energy error stays bounded. A base acceleration a(t) enters, in the pivot's
// frame, as the shifted gravity g - a(t_mid). The state's qd is M(q)^-1 p.
#pragma once
#include <Eigen/Cholesky>

#include "integrators/integrator.hpp"

namespace whip {

class Symplectic final : public FixedStepIntegrator {
 public:
  // Newton stops when the update is below newton_rtol * |q1 - q0| (about the
  // round-off of q1 for |q1 - q0| << |q|), or when it stops shrinking at the
  // round-off floor (below 1e-8 |q1 - q0|).
  static constexpr double newton_rtol = 1e-12;
  static constexpr int max_newton_iterations = 30;

  Symplectic(System system, double h);
  const char* name() const override { return "symplectic"; }
  void reset(double t0, const VectorRef& q, const VectorRef& qd) override;
  IntegratorStats stats() const override;
  const Eigen::VectorXd& momentum() const { return p_; }

 private:
  StepStatus do_step(double t, double t_next, double h) override;
  const Eigen::VectorXd& step_velocity() const override { return v_; }
  void sync_state() override;
  void evaluate(double t_mid, double h);  // F_ and R_ at delta_
  bool factor(double h);                  // J = M(qm)/h + B/2 + h K/4
  StepStatus singular(double t);
  static void compensated_add(Eigen::VectorXd& x, const Eigen::VectorXd& dx, Eigen::VectorXd& c);

  Eigen::VectorXd p_, delta_, d1_, d2_, qm_, v_, pm_, dT_, F_, R_, dx_, cq_, cp_;
  Eigen::MatrixXd J_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_, ldlt_mass_;
  long history_ = 0;    // steps since reset (for the predictor)
  int jacobian_age_ = -1;  // steps since the last factorization; -1: none
  long iterations_ = 0, factorizations_ = 0;
};

}  // namespace whip
