#include "integrators/semi_implicit_euler.hpp"

#include "dynamics/configuration.hpp"

namespace whip {

SemiImplicitEuler::SemiImplicitEuler(System system, double h, bool explicit_damping)
    : FixedStepIntegrator(std::move(system), h), explicit_damping_(explicit_damping),
      armature_(h * system_.model().damping) {}

StepStatus SemiImplicitEuler::do_step(double t, double /*t_next*/, double h) {
  const Status st = system_.acceleration(t, q_, qd_, explicit_damping_ ? nullptr : &armature_);
  if (st != Status::ok) return singular_at(t, system_.data().singular_joint);
  add_work(h, system_.input_power(t, q_, qd_, system_.tau()));
  qd_.noalias() += h * system_.data().qdd;
  if (model().has_rotations())
    integrate_configuration(model(), q_, qd_, h);  // d <- exp(h [w]x) d on the sphere
  else
    q_.noalias() += h * qd_;
  return {};
}

}  // namespace whip
