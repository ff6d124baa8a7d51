#include "dynamics/kinematics.hpp"

namespace whip {

void update_joint_transforms(const Model& model, Data& data, const VectorRef& q) {
  for (int i = 0; i < model.nv; ++i) {
    data.X[i].E.noalias() = axis_rotation(model.axis[i], q[i]).transpose();
    data.X[i].r = model.joint_origin[i];
  }
}

void forward_kinematics(const Model& model, Data& data, const VectorRef& q) {
  update_joint_transforms(model, data, q);
  for (int i = 0; i < model.nv; ++i) {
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

}  // namespace whip
