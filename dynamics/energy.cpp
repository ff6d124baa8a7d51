#include "dynamics/energy.hpp"

namespace whip {

double spring_energy(const Model& model, const VectorRef& q) {
  return 0.5 * (model.stiffness.array() * q.array().square()).sum();
}

Energy energy(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const Vec3& base_velocity) {
  forward_kinematics(model, data, q);
  Energy e;
  Motion v0 = Motion::Zero();
  v0.tail<3>() = base_velocity;
  for (int i = 0; i < model.nv; ++i) {
    const int p = model.parent[i];
    Motion vJ = Motion::Zero();
    vJ.head<3>() = model.axis[i] * qd[i];
    data.v[i] = data.X[i].apply_motion(p < 0 ? v0 : data.v[p]) + vJ;
    const Inertia& I = model.inertia[i];
    e.kinetic += 0.5 * data.v[i].dot(I.apply(data.v[i]));
    const Vec3 com = body_point(data, i, I.com);
    e.gravity -= I.mass * model.gravity.dot(com);
  }
  e.spring = spring_energy(model, q);
  return e;
}

}  // namespace whip
