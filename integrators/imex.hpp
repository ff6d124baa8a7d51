// An implicit-explicit Runge-Kutta scheme that treats the joint dampers
// implicitly (issue 34): ARS(2,3,3) of Ascher, Ruuth & Spiteri (1997,
// Appl. Numer. Math. 25, sec. 2.5), third order, gamma = (3 + sqrt 3) / 6.
// The split of qd' = M(q)^-1 (tau - K q - bias(q, qd)) - M(q)^-1 B qd:
//   explicit  F(q, qd) = M^-1 (tau - K q - bias)   (springs, gravity, Coriolis, the inputs),
//   implicit  G(q, qd) = -M^-1 B qd                  (the dampers: the stiff part, lambda_max(M^-1 B)
//                                                     = 23,479 1/s for the fitted whip),
// and q' = qd explicit. Stages i = 1, 2, 3 at c = (0, gamma, 1 - gamma):
//   Q_i = q + h sum_j<i a_ij V_j,  r_i = qd + h sum_j<i (a_ij F_j + at_ij G_j),
//   V_i = r_i + h at_ii G(Q_i, V_i)  <=>  (M(Q_i) + h gamma B) (V_i - r_i) = -h gamma B r_i,
// with the explicit tableau a = [[0], [gamma], [gamma - 1, 2 (1 - gamma)]] and
// the implicit at = [[0], [0, gamma], [0, 1 - 2 gamma, gamma]], both with weights
// b = (0, 1/2, 1/2): q+ = q + h/2 (V_2 + V_3), qd+ = qd + h/2 (F_2 + G_2 + F_3 + G_3).
// Each implicit stage is one ABA with the armature h gamma b_i at zero velocity,
// no gravity and the springs cancelled (a linear solve), and each F one ABA
// with the dampers cancelled; G_i = (V_i - r_i) / (h gamma). So a step costs five
// ABA calls and three input evaluations, and the step is bounded by accuracy
// rather than by the dampers (the implicit part is A-stable). Hinge trees only.
#pragma once
#include "integrators/integrator.hpp"

namespace whip {

class ImexDamping final : public FixedStepIntegrator {
 public:
  ImexDamping(System system, double h);
  const char* name() const override { return "imex"; }

 private:
  StepStatus do_step(double t, double t_next, double h) override;
  // F(Q, V) at time t into f (the dampers cancelled); its input power into *power.
  StepStatus explicit_part(double t, const Eigen::VectorXd& Q, const Eigen::VectorXd& V, Eigen::VectorXd& f,
                           double* power);
  // V = r + delta, (M(Q) + h gamma B) delta = -h gamma B r.
  StepStatus implicit_stage(double t, const Eigen::VectorXd& Q, const Eigen::VectorXd& r, Eigen::VectorXd& V);
  Eigen::VectorXd armature_, zero_, tau_, Q_, r_, V2_, V3_, F1_, F2_, F3_, G2_, G3_;
};

}  // namespace whip
