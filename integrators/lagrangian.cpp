#include "integrators/lagrangian.hpp"

namespace whip {

Vec3 relative_linear_momentum(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  forward_kinematics(model, data, q);
  Vec3 P = Vec3::Zero();
  for (int i = 0; i < model.nv; ++i) {
    const int par = model.parent[i];
    Motion vJ = Motion::Zero();
    vJ.head<3>() = model.axis[i] * qd[i];
    data.v[i] = par < 0 ? vJ : Motion(data.X[i].apply_motion(data.v[par]) + vJ);
    const Inertia& I = model.inertia[i];
    const Vec3 v_com = data.v[i].tail<3>() + data.v[i].head<3>().cross(I.com);  // body coordinates
    P += I.mass * (data.world_rotation[i] * v_com);
  }
  return P;
}

}  // namespace whip
