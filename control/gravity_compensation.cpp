#include "control/gravity_compensation.hpp"

#include "core/error.hpp"

namespace whip {

GravityCompensation::GravityCompensation(const Model& model) {
  const ModelSummary& s = model.summary;
  if (s.arm_dof == 0 || s.arm_bodies.size() != 2)
    throw InputError("gravity compensation needs an arm: expected arm = planar or spatial");
  const int upper = s.arm_bodies[0], fore = s.arm_bodies[1];
  loads_[0] = {upper, model.inertia[upper].com, model.inertia[upper].mass};
  loads_[1] = {fore, model.inertia[fore].com, model.inertia[fore].mass};
  loads_[2] = {fore, s.hand_offset, s.whip_mass};
  arm_dof_ = s.arm_dof;
}

void GravityCompensation::compute(const Model& model, Data& data, const VectorRef& q,
                                  Eigen::Ref<Eigen::VectorXd> tau_arm) const {
  forward_kinematics_prefix(model, data, q, arm_dof_);
  tau_arm.setZero();
  for (const Load& load : loads_) {
    const Vec3 point = body_point(data, load.body, load.local);
    const Vec3 force = -load.mass * model.gravity;
    // J^T f, column j of J = axis_j x (point - o_j) for the joints above the body.
    for (int j = load.body; j >= 0; j = model.parent[j]) {
      const Vec3 axis_world = data.world_rotation[j] * motion_axis(model, data, j);
      tau_arm[j] += axis_world.cross(point - data.world_position[j]).dot(force);
    }
  }
}

}  // namespace whip
