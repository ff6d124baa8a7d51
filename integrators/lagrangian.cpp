#include "integrators/lagrangian.hpp"

#include "core/planar.hpp"

namespace whip {
namespace {

void general(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> p,
             Eigen::Ref<Eigen::VectorXd> dT) {
  const int n = model.nv;
  update_joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) {  // body velocities, momenta
    const int par = model.parent[i];
    Motion vJ = Motion::Zero();
    vJ.head<3>() = model.axis[i] * qd[i];
    data.v[i] = par < 0 ? vJ : Motion(data.X[i].apply_motion(data.v[par]) + vJ);
    data.f[i] = model.inertia[i].apply(data.v[i]);
  }
  for (int i = n - 1; i >= 0; --i) {  // subtree momenta H_i in data.f
    const Vec3& s = model.axis[i];
    p[i] = s.dot(data.f[i].head<3>());
    dT[i] = -s.dot(cross_force(data.v[i], data.f[i]).head<3>());
    const int par = model.parent[i];
    if (par >= 0) data.f[par] += data.X[i].transpose_apply_force(data.f[i]);
  }
}

void planar_path(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                 Eigen::Ref<Eigen::VectorXd> p, Eigen::Ref<Eigen::VectorXd> dT) {
  const PlanarModel& pm = model.planar_model;
  const int n = model.nv;
  std::vector<planar::Transform>& X = data.X2;
  for (int i = 0; i < n; ++i) {
    const int par = model.parent[i];
    X[i].c = std::cos(q[i]);
    X[i].s = std::sin(q[i]);
    X[i].r = pm.placement[i];
    data.v2[i] = par < 0 ? Eigen::Vector3d::Zero() : X[i].apply_motion(data.v2[par]);
    data.v2[i][0] += qd[i];
    data.pA2[i] = pm.body_matrix[i] * data.v2[i];
  }
  for (int i = n - 1; i >= 0; --i) {
    p[i] = data.pA2[i][0];
    dT[i] = -planar::cross_force(data.v2[i], data.pA2[i])[0];
    const int par = model.parent[i];
    if (par >= 0) data.pA2[par] += X[i].transpose_apply_force(data.pA2[i]);
  }
}

}  // namespace

void momentum_and_kinetic_gradient(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                                   Eigen::Ref<Eigen::VectorXd> p, Eigen::Ref<Eigen::VectorXd> dT_dq) {
  if (model.planar)
    planar_path(model, data, q, qd, p, dT_dq);
  else
    general(model, data, q, qd, p, dT_dq);
}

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
