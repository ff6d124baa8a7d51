#include "dynamics/aba.hpp"
#include "dynamics/aba_detail.hpp"


namespace whip {

Status aba(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
           const AbaOptions& options) {
  if (model.planar) return aba_planar(model, data, q, qd, tau, options);
  if (model.axis_aligned) return aba_axis_aligned(model, data, q, qd, tau, options);
  return aba_general(model, data, q, qd, tau, options);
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
    const int k = model.axis_index[i];
    if (k >= 0)  // s = +-e_k: U is a signed column
      data.U[i] = s[k] * data.IA[i].col(k);
    else
      data.U[i].noalias() = data.IA[i].leftCols<3>() * s;
    data.D[i] = s.dot(data.U[i].head<3>()) + detail::armature_of(options, i);
    if (detail::is_singular(model, data, i)) return Status::singular;
    data.u[i] = tau[i] - model.stiffness[i] * q[i] - model.damping[i] * qd[i] - s.dot(data.pA[i].head<3>());
    const int p = model.parent[i];
    if (p < 0) continue;
    const double inv_d = 1.0 / data.D[i];
    Mat6& Ia = data.IA[i];  // no longer needed as I^A: becomes Ia in place
    Ia.noalias() -= (inv_d * data.U[i]) * data.U[i].transpose();
    const Force pa = data.pA[i] + Ia * data.c[i] + (data.u[i] * inv_d) * data.U[i];
    data.X[i].add_transpose_congruence(Ia, data.IA[p]);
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

}  // namespace whip
