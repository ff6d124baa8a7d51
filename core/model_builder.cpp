#include "core/model_builder.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace whip {
namespace {

void require_finite(double x, const std::string& what) {
  if (!std::isfinite(x)) throw InputError(fmt::format("{} = {} is not finite: expected a finite number", what, x));
}

void require_non_negative(double x, const std::string& what) {
  require_finite(x, what);
  if (x < 0.0) throw InputError(fmt::format("{} = {} is negative: expected >= 0", what, x));
}

void require_unit(const Vec3& axis, const std::string& who) {
  const double norm = axis.norm();
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-12)
    throw InputError(fmt::format("{}: axis ({}, {}, {}) has norm {}: expected a unit vector", who, axis.x(), axis.y(),
                                 axis.z(), norm));
}

}  // namespace

void ModelBuilder::set_axis(int joint, const Vec3& axis) {
  if (joint < 0 || joint >= fields_.nv)
    throw InputError(fmt::format("set_axis: joint {} does not exist: expected 0 <= joint < {}", joint, fields_.nv));
  require_unit(axis, fields_.joint_names[joint]);
  fields_.axis[joint] = axis;
}

int ModelBuilder::add_hinge(const HingeSpec& spec) {
  const std::string who = spec.name.empty() ? fmt::format("joint {}", fields_.nv) : spec.name;
  if (spec.parent < -1 || spec.parent >= fields_.nv)
    throw InputError(fmt::format("{}: parent {} does not exist: expected -1 or an index below {}", who, spec.parent, fields_.nv));
  require_unit(spec.axis, who);
  for (int k = 0; k < 3; ++k) require_finite(spec.origin[k], who + " origin");
  require_non_negative(spec.body.mass, who + " body mass");
  require_non_negative(spec.stiffness, who + " stiffness");
  require_non_negative(spec.damping, who + " damping");
  require_finite(spec.pivot_scale, who + " pivot scale");
  if (spec.pivot_scale <= 0.0) throw InputError(fmt::format("{}: pivot scale {} must be > 0", who, spec.pivot_scale));

  fields_.joint_type.resize(static_cast<std::size_t>(fields_.nv), JointKind::hinge);
  fields_.joint_type.push_back(JointKind::hinge);
  fields_.parent.push_back(spec.parent);
  fields_.joint_origin.push_back(spec.origin);
  fields_.axis.push_back(spec.axis);
  fields_.inertia.push_back(spec.body);
  fields_.pivot_scale.push_back(spec.pivot_scale);
  fields_.joint_names.push_back(who);
  const int n = fields_.nv + 1;
  if (fields_.stiffness.size() < n) {  // geometric growth: a resize per joint copies O(N^2) for N joints
    const Eigen::Index capacity = std::max<Eigen::Index>(n, 2 * fields_.stiffness.size());
    fields_.stiffness.conservativeResize(capacity);
    fields_.damping.conservativeResize(capacity);
  }
  fields_.stiffness[n - 1] = spec.stiffness;
  fields_.damping[n - 1] = spec.damping;
  fields_.nv = n;
  return n - 1;
}

int ModelBuilder::add_direction_node(const DirectionNodeSpec& spec) {
  // The rates at rest are about body x and -y: the hinge2 node's axes.
  HingeSpec h;
  h.parent = spec.parent;
  h.origin = spec.origin;
  h.axis = Vec3(1.0, 0.0, 0.0);
  h.stiffness = spec.stiffness;
  h.damping = spec.damping;
  h.pivot_scale = spec.pivot_scale;
  h.name = spec.name + " x";
  const int first = add_hinge(h);
  h.parent = first;
  h.origin = Vec3::Zero();
  h.axis = Vec3(0.0, -1.0, 0.0);
  h.body = spec.body;
  h.name = spec.name + " y";
  const int second = add_hinge(h);
  fields_.joint_type[static_cast<std::size_t>(first)] = JointKind::direction_first;
  fields_.joint_type[static_cast<std::size_t>(second)] = JointKind::direction_second;
  return second;
}

int ModelBuilder::add_ball_joint(const BallJointSpec& spec) {
  // The rates are the body angular velocity's x, y, z components (MuJoCo's ball qvel).
  const JointKind types[3] = {JointKind::ball_first, JointKind::ball_second, JointKind::ball_third};
  HingeSpec h;
  h.parent = spec.parent;
  h.origin = spec.origin;
  h.damping = spec.damping;
  h.pivot_scale = spec.pivot_scale;
  int body = -1;
  for (int k = 0; k < 3; ++k) {
    h.axis = Vec3::Unit(k);
    h.name = spec.name + (k == 0 ? " x" : k == 1 ? " y" : " z");
    if (k == 2) h.body = spec.body;
    body = add_hinge(h);
    fields_.joint_type[static_cast<std::size_t>(body)] = types[k];
    h.parent = body;
    h.origin = Vec3::Zero();
  }
  return body;
}

void ModelBuilder::set_tip(int body, const Vec3& offset) {
  fields_.tip_body = body;
  fields_.tip_offset = offset;
}

Model ModelBuilder::build() const {
  if (fields_.nv < 1) throw InputError("model has no joints: expected at least one");
  ModelFields m = fields_;
  m.stiffness.conservativeResize(m.nv);  // the growth's spare capacity
  m.damping.conservativeResize(m.nv);
  if (m.tip_body < 0) {
    m.tip_body = m.nv - 1;
    m.tip_offset = m.inertia.back().com;
  }
  return Model(std::move(m));
}

}  // namespace whip
