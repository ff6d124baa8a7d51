#include "dynamics/energy.hpp"

#include "core/direction_node.hpp"

namespace whip {

double spring_energy(const Model& model, const VectorRef& q) {
  if (!model.has_rotations()) return 0.5 * (model.stiffness.array() * q.array().square()).sum();
  double e = 0.0;
  for (int i = 0; i < model.nv; ++i) {
    const Joint& j = model.joint[i];
    if (j.kind == joint_kind::direction_second || j.kind >= joint_kind::ball_first) continue;  // one spring per
                                                                                       // direction node, none per ball
    const double angle = j.kind == joint_kind::direction_first ? direction_angle(q.data() + j.iq) : q[j.iq];
    e += 0.5 * model.stiffness[i] * angle * angle;  // 1/2 k q^2, a direction node's 1/2 k theta^2
  }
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
