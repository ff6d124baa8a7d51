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

namespace {

// The energies from the filled data.X, world_* and v.
Energy filled_energy(const Model& model, const Data& data, const VectorRef& q) {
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

}  // namespace

Energy stage_energy(const Model& model, const Data& data, const VectorRef& q, std::uint64_t state) {
  require_stage(data, Stage::velocity, state, "stage_energy");
  return filled_energy(model, data, q);
}

Vec3 stage_linear_momentum(const Model& model, const Data& data, std::uint64_t state) {
  require_stage(data, Stage::velocity, state, "stage_linear_momentum");
  Vec3 P = Vec3::Zero();
  for (int i = 0; i < model.nv; ++i) {
    const Inertia& I = model.inertia[i];
    const Vec3 v_com = data.v[i].tail<3>() + data.v[i].head<3>().cross(I.com);  // body coordinates
    P += I.mass * (data.world_rotation[i] * v_com);
  }
  return P;
}

Energy energy(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const Vec3& base_velocity) {
  forward_kinematics(model, data, q);
  body_velocities(model, data, qd, base_velocity);
  return filled_energy(model, data, q);
}

}  // namespace whip
