// The classic explicit 4-stage Runge-Kutta scheme on (q, qd), fixed step.
// The work integral is integrated as one more state component.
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
  Eigen::VectorXd q2_, qd2_, q3_, qd3_, q4_, qd4_, a1_, a2_, a3_, a4_;
};

}  // namespace whip
