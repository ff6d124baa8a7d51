#include "dynamics/kinematics.hpp"

namespace whip {

namespace {

void update_joint_transforms_prefix(const Model& model, Data& data, const VectorRef& q, int count) {
  for (int i = 0; i < count; ++i) {
    Transform& X = data.X[i];
    const int k = model.axis_index[i];
    X.r = model.joint_origin[i];
    X.translates = !X.r.isZero();
    X.translation_axis = model.origin_axis[i];
    X.axis_index = k;
    if (k < 0) {
      X.E.noalias() = axis_rotation(model.axis[i], q[i]).transpose();
      continue;
    }
    X.c = std::cos(q[i]);
    X.s = model.axis[i][k] * std::sin(q[i]);  // axis = +-e_k
    const int a = (k + 1) % 3, b = (k + 2) % 3;
    X.E.setIdentity();  // E = R^T, R the rotation about +e_k by (c, s)
    X.E(a, a) = X.c;
    X.E(b, b) = X.c;
    X.E(a, b) = X.s;
    X.E(b, a) = -X.s;
  }
}

}  // namespace

void update_joint_transforms(const Model& model, Data& data, const VectorRef& q) {
  update_joint_transforms_prefix(model, data, q, model.nv);
}

void forward_kinematics(const Model& model, Data& data, const VectorRef& q) {
  forward_kinematics_prefix(model, data, q, model.nv);
}

void forward_kinematics_prefix(const Model& model, Data& data, const VectorRef& q, int count) {
  update_joint_transforms_prefix(model, data, q, count);
  for (int i = 0; i < count; ++i) {
    const int p = model.parent[i];
    if (p < 0) {
      data.world_rotation[i] = data.X[i].E.transpose();
      data.world_position[i] = model.joint_origin[i];
    } else {
      data.world_rotation[i].noalias() = data.world_rotation[p] * data.X[i].E.transpose();
      data.world_position[i] = data.world_position[p] + data.world_rotation[p] * model.joint_origin[i];
    }
  }
}

Vec3 point_position(const Model& model, const VectorRef& q, int body, const Vec3& local) {
  Vec3 p = local;
  for (int j = body; j >= 0; j = model.parent[j]) {  // p in body j's frame -> parent's frame
    const int k = model.axis_index[j];
    if (k < 0) {
      p = axis_rotation(model.axis[j], q[j]) * p;
    } else {
      const double c = std::cos(q[j]), s = model.axis[j][k] * std::sin(q[j]);
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      const double pa = p[a], pb = p[b];
      p[a] = c * pa - s * pb;
      p[b] = s * pa + c * pb;
    }
    p += model.joint_origin[j];
  }
  return p;
}

Eigen::VectorXd point_reach(const Model& model, int body, const Vec3& local) {
  Eigen::VectorXd reach = Eigen::VectorXd::Zero(model.nv);
  double r = local.norm();
  for (int j = body; j >= 0; j = model.parent[j]) {  // joint j turns the point about its origin
    reach[j] = r;
    r += model.joint_origin[j].norm();
  }
  return reach;
}

}  // namespace whip
