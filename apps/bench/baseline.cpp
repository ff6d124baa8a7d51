#include "apps/bench/baseline.hpp"

#include <cmath>

namespace whip::baseline {
namespace {

// The transforms as the general path always built them: a coordinate-axis
// hinge gets the cheap rotation fields of Transform, any other the full E.
void update_transforms(const Model& model, Scratch& s, const VectorRef& q) {
  for (int i = 0; i < model.nv; ++i) {
    Transform& X = s.X[i];
    const Vec3& axis = model.axis[i];
    int k = -1;
    for (int a = 0; a < 3; ++a)
      if (std::abs(axis[a]) == 1.0 && axis.squaredNorm() == 1.0) k = a;
    X.r = model.joint_origin[i];
    X.translates = !X.r.isZero();
    X.translation_axis = model.joint[i].origin_axis;
    X.axis_index = k;
    if (k < 0) {
      X.E.noalias() = axis_rotation(axis, q[i]).transpose();
      continue;
    }
    X.c = std::cos(q[i]);
    X.s = axis[k] * std::sin(q[i]);
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    X.E.setIdentity();
    X.E(a, a) = X.c;
    X.E(b, b) = X.c;
    X.E(a, b) = X.s;
    X.E(b, a) = -X.s;
  }
}

}  // namespace

Scratch::Scratch(const Model& model) {
  const auto n = static_cast<std::size_t>(model.nv);
  X.resize(n);
  v.assign(n, Motion::Zero());
  a.assign(n, Motion::Zero());
  c.assign(n, Motion::Zero());
  f.assign(n, Force::Zero());
  pA.assign(n, Force::Zero());
  IA.assign(n, Mat6::Zero());
  U.assign(n, Vec6::Zero());
  D = u = qdd = tau = Eigen::VectorXd::Zero(model.nv);
  M = Eigen::MatrixXd::Zero(model.nv, model.nv);
}

Status aba(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
           const AbaOptions& options) {
  const int n = model.nv;
  s.singular_joint = -1;
  update_transforms(model, s, q);
  for (int i = 0; i < n; ++i) {  // velocities, bias accelerations and forces
    const int p = model.parent[i];
    Motion vJ = Motion::Zero();
    vJ.head<3>() = model.axis[i] * qd[i];
    if (p < 0) {
      s.v[i] = vJ;
      s.c[i].setZero();
    } else {
      s.v[i] = s.X[i].apply_motion(s.v[p]) + vJ;
      s.c[i] = cross_motion(s.v[i], vJ);
    }
    s.IA[i] = model.body_matrix[i];
    s.pA[i] = cross_force(s.v[i], model.inertia[i].apply(s.v[i]));
  }
  for (int i = n - 1; i >= 0; --i) {  // articulated inertias
    const Vec3& ax = model.axis[i];
    const int k = s.X[i].axis_index;
    if (k >= 0)  // ax = +-e_k: U is a signed column
      s.U[i] = ax[k] * s.IA[i].col(k);
    else
      s.U[i].noalias() = s.IA[i].leftCols<3>() * ax;
    s.D[i] = ax.dot(s.U[i].head<3>()) + (options.armature ? (*options.armature)[i] : 0.0);
    if (s.D[i] <= Model::singular_pivot_ratio * model.pivot_scale[i]) {
      s.singular_joint = i;
      return Status::singular;
    }
    s.u[i] = tau[i] - model.stiffness[i] * q[i] - model.damping[i] * qd[i] - ax.dot(s.pA[i].head<3>());
    const int p = model.parent[i];
    if (p < 0) continue;
    const double inv_d = 1.0 / s.D[i];
    Mat6& Ia = s.IA[i];
    Ia.noalias() -= (inv_d * s.U[i]) * s.U[i].transpose();
    const Force pa = s.pA[i] + Ia * s.c[i] + (s.u[i] * inv_d) * s.U[i];
    s.X[i].add_transpose_congruence(Ia, s.IA[p]);
    s.pA[p] += s.X[i].transpose_apply_force(pa);
  }
  Motion a0 = Motion::Zero();
  a0.tail<3>() = options.base_acceleration - model.gravity;
  for (int i = 0; i < n; ++i) {  // accelerations
    const int p = model.parent[i];
    const Motion ap = s.X[i].apply_motion(p < 0 ? a0 : s.a[p]) + s.c[i];
    s.qdd[i] = (s.u[i] - s.U[i].dot(ap)) / s.D[i];
    s.a[i] = ap;
    s.a[i].head<3>() += model.axis[i] * s.qdd[i];
  }
  return Status::ok;
}

const Eigen::VectorXd& rnea(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
                            const VectorRef& qdd, const Vec3& base_acceleration) {
  const int n = model.nv;
  update_transforms(model, s, q);
  Motion a0 = Motion::Zero();
  a0.tail<3>() = base_acceleration - model.gravity;
  for (int i = 0; i < n; ++i) {
    const int p = model.parent[i];
    Motion vJ = Motion::Zero();
    vJ.head<3>() = model.axis[i] * qd[i];
    if (p < 0) {
      s.v[i] = vJ;
      s.a[i] = s.X[i].apply_motion(a0);
    } else {
      s.v[i] = s.X[i].apply_motion(s.v[p]) + vJ;
      s.a[i] = s.X[i].apply_motion(s.a[p]) + cross_motion(s.v[i], vJ);
    }
    s.a[i].head<3>() += model.axis[i] * qdd[i];
    const Inertia& I = model.inertia[i];
    s.f[i] = I.apply(s.a[i]) + cross_force(s.v[i], I.apply(s.v[i]));
  }
  for (int i = n - 1; i >= 0; --i) {
    s.tau[i] = model.axis[i].dot(s.f[i].head<3>()) + model.stiffness[i] * q[i] + model.damping[i] * qd[i];
    const int p = model.parent[i];
    if (p >= 0) s.f[p] += s.X[i].transpose_apply_force(s.f[i]);
  }
  return s.tau;
}

const Eigen::MatrixXd& crba(const Model& model, Scratch& s, const VectorRef& q) {
  const int n = model.nv;
  update_transforms(model, s, q);
  for (int i = 0; i < n; ++i) s.IA[i] = model.body_matrix[i];  // composite inertias
  for (int i = n - 1; i >= 0; --i) {
    const int p = model.parent[i];
    if (p >= 0) s.X[i].add_transpose_congruence(s.IA[i], s.IA[p]);
  }
  for (int i = 0; i < n; ++i) {
    Force F = s.IA[i].leftCols<3>() * model.axis[i];
    s.M(i, i) = model.axis[i].dot(F.head<3>());
    int j = i;
    while (model.parent[j] >= 0) {
      F = s.X[j].transpose_apply_force(F);
      j = model.parent[j];
      s.M(i, j) = s.M(j, i) = model.axis[j].dot(F.head<3>());
    }
  }
  return s.M;
}

}  // namespace whip::baseline
