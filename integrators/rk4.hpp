// The classic explicit 4-stage Runge-Kutta scheme on (q, qd), fixed step.
// The work integral is integrated as one more state component. A direction
// node's d is integrated in R^3 with its sphere-tangent rate d' = w x d (the
// exact flow keeps |d| = 1; the stages read d / |d|) and put back on the unit
// sphere after each step: 4th order, as in the embedding.
#pragma once
#include "integrators/integrator.hpp"

namespace whip {

class Rk4 final : public FixedStepIntegrator {
 public:
  Rk4(System system, double h);
  const char* name() const override { return "rk4"; }

 private:
  StepStatus do_step(double t, double t_next, double h) override;
  // Stage derivative at (t, q, qd): acceleration into a, power returned in *power.
  StepStatus stage(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& a, double* power);
  // The configuration rate at a stage: qd itself for hinge trees, else into `rate`.
  const Eigen::VectorXd& rate(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& rate);
  Eigen::VectorXd q2_, qd2_, q3_, qd3_, q4_, qd4_, a1_, a2_, a3_, a4_;
  Eigen::VectorXd r1_, r2_, r3_, r4_;  // configuration rates (size nq), direction nodes only
};

}  // namespace whip
