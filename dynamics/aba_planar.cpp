// Planar ABA in body coordinates with 3-vector spatial algebra in the x-z
// plane (motion [w; vx; vz]). A world-frame variant was tried: no faster, and
// less accurate for long chains (its inertias carry |x|^2 about the origin).
#include "core/planar.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/aba_detail.hpp"

namespace whip {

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
    data.D[i] = data.U2[i][0] + detail::armature_of(options, i);
    if (detail::is_singular(model, data, i)) return Status::singular;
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
