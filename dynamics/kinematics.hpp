// Forward kinematics: joint transforms, body poses, points and the whip tip.
#pragma once
#include <Eigen/Core>

#include "core/data.hpp"
#include "core/model.hpp"

namespace whip {

using VectorRef = Eigen::Ref<const Eigen::VectorXd>;

// The stages (core/data.hpp): position_stage fills data.X, world_rotation and
// world_position for q, and stamps Data {position, state}; velocity_stage then
// fills data.v for qd with the pivot at rest (RBDA eq. 5.7) and stamps
// {velocity, state}. It throws InputError unless Data holds the position stage
// of the same state. `state` names the caller's state (Integrator::state_id).
void position_stage(const Model& model, Data& data, const VectorRef& q, std::uint64_t state);
void velocity_stage(const Model& model, Data& data, const VectorRef& qd, std::uint64_t state);
// Throws InputError naming `who` unless data.holds(stage, state): the checked
// entry point of every reader of the stages.
void require_stage(const Data& data, Stage stage, std::uint64_t state, const char* who);

// Fills data.X (parent -> body transforms) for configuration q.
void update_joint_transforms(const Model& model, Data& data, const VectorRef& q);
// Fills data.X, data.world_rotation and data.world_position (the position
// stage of no particular state: Data::unnamed_state).
void forward_kinematics(const Model& model, Data& data, const VectorRef& q);
// The same for bodies 0 .. count-1 only (parents precede children), e.g. the arm.
void forward_kinematics_prefix(const Model& model, Data& data, const VectorRef& q, int count);

// The angular motion axis s_i of joint i in its body's frame, S_i = [s_i; 0]
// (every joint here turns its body about the body origin), after
// forward_kinematics: model.axis[i] (a direction node's parts: body x and -y).
Vec3 motion_axis(const Model& model, const Data& data, int i);
// data.v: body velocities v_i = X_i v_p + S_i qd_i (RBDA eq. 5.7), the root's
// parent moving at `base_velocity` (linear), after forward_kinematics.
void body_velocities(const Model& model, Data& data, const VectorRef& qd, const Vec3& base_velocity = Vec3::Zero());

// World position of `local` in `body` for configuration q, walking from the
// body up to the root: no Data, one sin/cos per joint on the path.
Vec3 point_position(const Model& model, const VectorRef& q, int body, const Vec3& local);

// reach_j >= |d point / d q_j| at every q: the sum of the joint offsets from
// joint j out to the point, plus |local|; 0 for joints that do not move it.
// So |point(q1) - point(q2)| <= sum_j reach_j |q1_j - q2_j|.
Eigen::VectorXd point_reach(const Model& model, int body, const Vec3& local);

// World position of `local` (body frame) after forward_kinematics.
inline Vec3 body_point(const Data& data, int body, const Vec3& local) {
  return data.world_position[body] + data.world_rotation[body] * local;
}
// The whip tip (the last point mass) after forward_kinematics.
inline Vec3 tip_position(const Model& model, const Data& data) {
  return body_point(data, model.tip_body, model.tip_offset);
}

}  // namespace whip
