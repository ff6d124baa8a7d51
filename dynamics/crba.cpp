#include "dynamics/crba.hpp"

namespace whip {

const Eigen::MatrixXd& crba(const Model& model, Data& data, const VectorRef& q) {
  return model.planar ? crba_planar(model, data, q) : crba_general(model, data, q);
}

const Eigen::MatrixXd& crba_general(const Model& model, Data& data, const VectorRef& q) {
  const int n = model.nv;
  update_joint_transforms(model, data, q);
  for (int i = 0; i < n; ++i) data.IA[i] = model.body_matrix[i];  // composite inertias
  for (int i = n - 1; i >= 0; --i) {
    const int p = model.parent[i];
    if (p >= 0) data.X[i].add_transpose_congruence(data.IA[i], data.IA[p]);
  }
  for (int i = 0; i < n; ++i) {
    Force F = data.IA[i].leftCols<3>() * model.axis[i];
    data.M(i, i) = model.axis[i].dot(F.head<3>());
    int j = i;
    while (model.parent[j] >= 0) {
      F = data.X[j].transpose_apply_force(F);
      j = model.parent[j];
      data.M(i, j) = data.M(j, i) = model.axis[j].dot(F.head<3>());
    }
  }
  return data.M;
}

const Eigen::MatrixXd& crba_planar(const Model& model, Data& data, const VectorRef& q) {
  const PlanarModel& pm = model.planar_model;
  const int n = model.nv;
  std::vector<planar::Transform>& X = data.X2;
  for (int i = 0; i < n; ++i) {
    X[i].c = std::cos(q[i]);
    X[i].s = std::sin(q[i]);
    X[i].r = pm.placement[i];
    data.IA2[i] = pm.body_matrix[i];
  }
  for (int i = n - 1; i >= 0; --i) {
    const int p = model.parent[i];
    if (p >= 0) data.IA2[p] += X[i].transpose_congruence(data.IA2[i]);
  }
  for (int i = 0; i < n; ++i) {
    Eigen::Vector3d F = data.IA2[i].col(0);
    data.M(i, i) = F[0];
    int j = i;
    while (model.parent[j] >= 0) {
      F = X[j].transpose_apply_force(F);
      j = model.parent[j];
      data.M(i, j) = data.M(j, i) = F[0];
    }
  }
  return data.M;
}

}  // namespace whip
