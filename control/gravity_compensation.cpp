#include "control/gravity_compensation.hpp"

#include "core/error.hpp"

namespace whip {

GravityCompensation::GravityCompensation(const Model& model) {
  const ModelSummary& s = model.summary;
  const std::size_t bodies = s.arm_bodies.size();
  if (s.arm_dof == 0 || bodies < 2 || bodies + 1 > loads_.size())
    throw InputError("gravity compensation needs an arm: expected arm = planar, planar-wrist or spatial");
  for (std::size_t k = 0; k < bodies; ++k) {
    const int b = s.arm_bodies[k];
    loads_[k] = {b, model.inertia[b].com, model.inertia[b].mass};
  }
  loads_[bodies] = {s.arm_bodies.back(), s.hand_offset, s.whip_mass};
  loads_count_ = bodies + 1;
  arm_dof_ = s.arm_dof;
}

void GravityCompensation::compute(const Model& model, Data& data, const VectorRef& q,
                                  Eigen::Ref<Eigen::VectorXd> tau_arm) const {
  forward_kinematics_prefix(model, data, q, arm_dof_);
  tau_arm.setZero();
  for (std::size_t k = 0; k < loads_count_; ++k) {
    const Load& load = loads_[k];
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
