// MuJoCo 2.2's `Euler` integrator. Joint damping is implicit: (M + h B) a =
// tau - K q - B qd - bias, solved by ABA with armature h b_i; then
// qd <- qd + h a and q <- q + h qd (the new velocity; a direction node's d
// turns on the sphere, d <- exp(h [w]x) d, dynamics/configuration.hpp). explicit_damping drops
// the armature (an ablation: unstable for h max eig(M^-1 B) > 2).
#pragma once
#include "integrators/integrator.hpp"

namespace whip {

class SemiImplicitEuler final : public FixedStepIntegrator {
 public:
  SemiImplicitEuler(System system, double h, bool explicit_damping = false);
  const char* name() const override { return "semi-implicit-euler"; }

 private:
  StepStatus do_step(double t, double t_next, double h) override;
  bool explicit_damping_;
  Eigen::VectorXd armature_;  // h b_i
};

}  // namespace whip
