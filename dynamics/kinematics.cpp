#include "dynamics/kinematics.hpp"

#include <fmt/format.h>

#include "core/error.hpp"
#include "dynamics/checks.hpp"
#include "dynamics/joint_visitor.hpp"

namespace whip {

namespace {

DirectionScratch* direction_of(const Model& model, Data& data, int i) {
  const Joint& j = model.joint[i];
  const bool direction = j.kind == JointKind::direction_first || j.kind == JointKind::direction_second;
  return direction ? &data.direction[static_cast<std::size_t>(j.slot)] : nullptr;
}

BallScratch* ball_of(const Model& model, Data& data, int i) {
  const Joint& j = model.joint[i];
  return j.kind >= JointKind::ball_first ? &data.ball[static_cast<std::size_t>(j.slot)] : nullptr;
}

// X_i from each joint's traits (the joint's own rotation and shift).
void update_joint_transforms_prefix(const Model& model, Data& data, const VectorRef& q, int count) {
  for (int i = 0; i < count; ++i) {
    Transform& X = data.X[i];
    joints::visit_spatial(model.joint[i], X.c, X.s, &X.E, direction_of(model, data, i), ball_of(model, data, i), [&](auto& J) {
      J.calc(q.data() + model.joint[i].iq);
      J.transform(X);
    });
  }
}

void check(const char* who, const Model& model, const Data& data, const VectorRef& q) {
  if (data.nv != model.nv) detail::throw_data(who, model, data);
  detail::check_size(who, "q", q.size(), "model.nq", model.nq);
}

}  // namespace

void update_joint_transforms(const Model& model, Data& data, const VectorRef& q) {
  check("update_joint_transforms", model, data, q);
  update_joint_transforms_prefix(model, data, q, model.nv);
  data.stamp(Stage::none, Data::unnamed_state);
}

void forward_kinematics(const Model& model, Data& data, const VectorRef& q) {
  forward_kinematics_prefix(model, data, q, model.nv);
}

void position_stage(const Model& model, Data& data, const VectorRef& q, std::uint64_t state) {
  forward_kinematics_prefix(model, data, q, model.nv);
  data.stamp(Stage::position, state);
}

void velocity_stage(const Model& model, Data& data, const VectorRef& qd, std::uint64_t state) {
  require_stage(data, Stage::position, state, "velocity_stage");
  detail::check_size("velocity_stage", "qd", qd.size(), "model.nv", model.nv);
  body_velocities(model, data, qd);
  data.stamp(Stage::velocity, state);
}

void require_stage(const Data& data, Stage stage, std::uint64_t state, const char* who) {
  if (data.holds(stage, state)) return;
  const bool same = data.state == state;
  throw InputError(fmt::format("{} needs the {} stage of state {}: the Data holds the {} stage of {}", who,
                               to_string(stage), state, same ? to_string(data.stage) : "(any)",
                               same ? "that state" : "another state"));
}

void forward_kinematics_prefix(const Model& model, Data& data, const VectorRef& q, int count) {
  check("forward_kinematics", model, data, q);
  if (count < 0 || count > model.nv)
    detail::throw_size("forward_kinematics_prefix", "count", count, "at most model.nv", model.nv);
  update_joint_transforms_prefix(model, data, q, count);
  data.stamp(count == model.nv ? Stage::position : Stage::none, Data::unnamed_state);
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

Vec3 motion_axis(const Model& model, const Data& /*data*/, int i) {
  // A direction node's axes are constant in its body frame, x then -y, and the
  // builder stores them as its two parts' axes (core/model_builder.cpp).
  return model.axis[i];
}

void body_velocities(const Model& model, Data& data, const VectorRef& qd, const Vec3& base_velocity) {
  Motion v0 = Motion::Zero();
  v0.tail<3>() = base_velocity;
  for (int i = 0; i < model.nv; ++i) {
    const int p = model.parent[i];
    Motion vJ = Motion::Zero();
    vJ.head<3>() = motion_axis(model, data, i) * qd[i];
    data.v[i] = data.X[i].apply_motion(p < 0 ? v0 : data.v[p]) + vJ;
  }
  data.stamp(data.stage >= Stage::position ? Stage::velocity : Stage::none, Data::unnamed_state);
}

Vec3 point_position(const Model& model, const VectorRef& q, int body, const Vec3& local) {
  detail::check_size("point_position", "q", q.size(), "model.nq", model.nq);
  Vec3 p = local;
  Transform X;
  DirectionScratch dir;  // a direction node's second body needs none of it: its transform is the identity
  BallScratch ball;      // nor a ball joint's second and third
  for (int j = body; j >= 0; j = model.parent[j]) {  // p in body j's frame -> parent's frame
    joints::visit_spatial(model.joint[j], X.c, X.s, &X.E, &dir, &ball, [&](auto& J) {
      J.calc(q.data() + model.joint[j].iq);
      J.transform(X);
    });
    p = X.rotate_out(p) + model.joint_origin[j];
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
