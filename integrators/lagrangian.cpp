#include "integrators/lagrangian.hpp"

namespace whip {

Vec3 relative_linear_momentum(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  forward_kinematics(model, data, q);
  body_velocities(model, data, qd);
  Vec3 P = Vec3::Zero();
  for (int i = 0; i < model.nv; ++i) {
    const Inertia& I = model.inertia[i];
    const Vec3 v_com = data.v[i].tail<3>() + data.v[i].head<3>().cross(I.com);  // body coordinates
    P += I.mass * (data.world_rotation[i] * v_com);
  }
  return P;
}

}  // namespace whip
