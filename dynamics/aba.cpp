#include "dynamics/aba.hpp"

#include "core/planar.hpp"

namespace whip {
namespace {

double armature_of(const AbaOptions& o, int i) { return o.armature ? (*o.armature)[i] : 0.0; }

bool is_singular(const Model& model, Data& data, int i) {
  if (data.D[i] > Model::singular_pivot_ratio * model.pivot_scale[i]) return false;
  data.singular_joint = i;
  return true;
}

}  // namespace

Status aba(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
           const AbaOptions& options) {
  return model.planar ? aba_planar(model, data, q, qd, tau, options) : aba_general(model, data, q, qd, tau, options);
}

Status aba_general(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
                   const AbaOptions& options) {
  const int n = model.nv;
  data.singular_joint = -1;
  update_joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) {  // velocities, bias accelerations and forces
    const int p = model.parent[i];
    Motion vJ = Motion::Zero();
    vJ.head<3>() = model.axis[i] * qd[i];
    if (p < 0) {
      data.v[i] = vJ;
      data.c[i].setZero();
    } else {
      data.v[i] = data.X[i].apply_motion(data.v[p]) + vJ;
      data.c[i] = cross_motion(data.v[i], vJ);
    }
    data.IA[i] = model.body_matrix[i];
    data.pA[i] = cross_force(data.v[i], model.inertia[i].apply(data.v[i]));
  }
  for (int i = n - 1; i >= 0; --i) {  // articulated inertias
    const Vec3& s = model.axis[i];
    data.U[i].noalias() = data.IA[i].leftCols<3>() * s;
    data.D[i] = s.dot(data.U[i].head<3>()) + armature_of(options, i);
    if (is_singular(model, data, i)) return Status::singular;
    data.u[i] = tau[i] - model.stiffness[i] * q[i] - model.damping[i] * qd[i] - s.dot(data.pA[i].head<3>());
    const int p = model.parent[i];
    if (p < 0) continue;
    const double inv_d = 1.0 / data.D[i];
    Mat6 Ia = data.IA[i];
    Ia.noalias() -= (inv_d * data.U[i]) * data.U[i].transpose();
    const Force pa = data.pA[i] + Ia * data.c[i] + (data.u[i] * inv_d) * data.U[i];
    data.IA[p] += data.X[i].transpose_congruence(Ia);
    data.pA[p] += data.X[i].transpose_apply_force(pa);
  }
  Motion a0 = Motion::Zero();
  a0.tail<3>() = options.base_acceleration - model.gravity;
  for (int i = 0; i < n; ++i) {  // accelerations
    const int p = model.parent[i];
    const Motion ap = data.X[i].apply_motion(p < 0 ? a0 : data.a[p]) + data.c[i];
    data.qdd[i] = (data.u[i] - data.U[i].dot(ap)) / data.D[i];
    data.a[i] = ap;
    data.a[i].head<3>() += model.axis[i] * data.qdd[i];
  }
  return Status::ok;
}

Status aba_planar(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
                  const AbaOptions& options) {
  using planar::Vec2;
  const PlanarModel& pm = model.planar_model;
  const int n = model.nv;
  data.singular_joint = -1;
  std::vector<planar::Transform>& X = data.X2;
  for (int i = 0; i < n; ++i) {
    const int p = model.parent[i];
    X[i].c = std::cos(q[i]);
    X[i].s = std::sin(q[i]);
    X[i].r = pm.placement[i];
    if (p < 0) {
      data.v2[i] = Eigen::Vector3d(qd[i], 0.0, 0.0);
      data.c2[i].setZero();
    } else {
      data.v2[i] = X[i].apply_motion(data.v2[p]);
      data.v2[i][0] += qd[i];
      data.c2[i] = planar::cross_motion(data.v2[i], Eigen::Vector3d(qd[i], 0.0, 0.0));
    }
    data.IA2[i] = pm.body_matrix[i];
    data.pA2[i] = planar::cross_force(data.v2[i], pm.body_matrix[i] * data.v2[i]);
  }
  for (int i = n - 1; i >= 0; --i) {
    data.U2[i] = data.IA2[i].col(0);
    data.D[i] = data.U2[i][0] + armature_of(options, i);
    if (is_singular(model, data, i)) return Status::singular;
    data.u[i] = tau[i] - model.stiffness[i] * q[i] - model.damping[i] * qd[i] - data.pA2[i][0];
    const int p = model.parent[i];
    if (p < 0) continue;
    const double inv_d = 1.0 / data.D[i];
    Eigen::Matrix3d Ia = data.IA2[i];
    Ia.noalias() -= (inv_d * data.U2[i]) * data.U2[i].transpose();
    const Eigen::Vector3d pa = data.pA2[i] + Ia * data.c2[i] + (data.u[i] * inv_d) * data.U2[i];
    data.IA2[p] += X[i].transpose_congruence(Ia);
    data.pA2[p] += X[i].transpose_apply_force(pa);
  }
  const Vec2 base = Vec2(options.base_acceleration.x(), options.base_acceleration.z()) - pm.gravity;
  const Eigen::Vector3d a0(0.0, base.x(), base.y());
  for (int i = 0; i < n; ++i) {
    const int p = model.parent[i];
    const Eigen::Vector3d ap = X[i].apply_motion(p < 0 ? a0 : data.a2[p]) + data.c2[i];
    data.qdd[i] = (data.u[i] - data.U2[i].dot(ap)) / data.D[i];
    data.a2[i] = ap;
    data.a2[i][0] += data.qdd[i];
  }
  return Status::ok;
}

}  // namespace whip
