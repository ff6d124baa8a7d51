#include "dynamics/rnea.hpp"

namespace whip {

const Eigen::VectorXd& rnea(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                            const VectorRef& qdd, const Vec3& base_acceleration) {
  return model.planar ? rnea_planar(model, data, q, qd, qdd, base_acceleration)
                      : rnea_general(model, data, q, qd, qdd, base_acceleration);
}

const Eigen::VectorXd& rnea_general(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                                    const VectorRef& qdd, const Vec3& base_acceleration) {
  const int n = model.nv;
  update_joint_transforms(model, data, q);
  Motion a0 = Motion::Zero();
  a0.tail<3>() = base_acceleration - model.gravity;
  for (int i = 0; i < n; ++i) {
    const int p = model.parent[i];
    Motion vJ = Motion::Zero();
    vJ.head<3>() = model.axis[i] * qd[i];
    if (p < 0) {
      data.v[i] = vJ;
      data.a[i] = data.X[i].apply_motion(a0);
    } else {
      data.v[i] = data.X[i].apply_motion(data.v[p]) + vJ;
      data.a[i] = data.X[i].apply_motion(data.a[p]) + cross_motion(data.v[i], vJ);
    }
    data.a[i].head<3>() += model.axis[i] * qdd[i];
    const Inertia& I = model.inertia[i];
    data.f[i] = I.apply(data.a[i]) + cross_force(data.v[i], I.apply(data.v[i]));
  }
  for (int i = n - 1; i >= 0; --i) {
    data.tau[i] = model.axis[i].dot(data.f[i].head<3>()) + model.stiffness[i] * q[i] + model.damping[i] * qd[i];
    const int p = model.parent[i];
    if (p >= 0) data.f[p] += data.X[i].transpose_apply_force(data.f[i]);
  }
  return data.tau;
}

const Eigen::VectorXd& rnea_planar(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                                   const VectorRef& qdd, const Vec3& base_acceleration) {
  const PlanarModel& pm = model.planar_model;
  const int n = model.nv;
  std::vector<planar::Transform>& X = data.X2;
  const planar::Vec2 base = planar::Vec2(base_acceleration.x(), base_acceleration.z()) - pm.gravity;
  const Eigen::Vector3d a0(0.0, base.x(), base.y());
  for (int i = 0; i < n; ++i) {
    const int p = model.parent[i];
    X[i].c = std::cos(q[i]);
    X[i].s = std::sin(q[i]);
    X[i].r = pm.placement[i];
    const Eigen::Vector3d vJ(qd[i], 0.0, 0.0);
    if (p < 0) {
      data.v2[i] = vJ;
      data.a2[i] = X[i].apply_motion(a0);
    } else {
      data.v2[i] = X[i].apply_motion(data.v2[p]) + vJ;
      data.a2[i] = X[i].apply_motion(data.a2[p]) + planar::cross_motion(data.v2[i], vJ);
    }
    data.a2[i][0] += qdd[i];
    const Eigen::Matrix3d& I = pm.body_matrix[i];
    data.pA2[i] = I * data.a2[i] + planar::cross_force(data.v2[i], I * data.v2[i]);  // body force
  }
  for (int i = n - 1; i >= 0; --i) {
    data.tau[i] = data.pA2[i][0] + model.stiffness[i] * q[i] + model.damping[i] * qd[i];
    const int p = model.parent[i];
    if (p >= 0) data.pA2[p] += X[i].transpose_apply_force(data.pA2[i]);
  }
  return data.tau;
}

const Eigen::VectorXd& bias_torques(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  return rnea(model, data, q, qd, data.zeros);
}

}  // namespace whip
