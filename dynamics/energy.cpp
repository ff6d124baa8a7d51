#include "dynamics/energy.hpp"

#include "core/joint_configuration.hpp"

namespace whip {

double spring_energy(const Model& model, const VectorRef& q) {
  if (!model.has_rotations()) return 0.5 * (model.stiffness.array() * q.array().square()).sum();
  double e = 0.0;  // one spring per hinge and per direction node, none per ball joint
  joints::visit_joint_rules(model, [&](auto rules, const Joint& j, int i) {
    e += rules.spring_energy(q.data() + j.iq, model.stiffness[i]);
  });
  return e;
}

Energy energy(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const Vec3& base_velocity) {
  forward_kinematics(model, data, q);
  body_velocities(model, data, qd, base_velocity);
  Energy e;
  for (int i = 0; i < model.nv; ++i) {
    const Inertia& I = model.inertia[i];
    e.kinetic += 0.5 * data.v[i].dot(I.apply(data.v[i]));
    const Vec3 com = body_point(data, i, I.com);
    e.gravity -= I.mass * model.gravity.dot(com);
  }
  e.spring = spring_energy(model, q);
  return e;
}

}  // namespace whip
