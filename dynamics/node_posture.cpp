#include "dynamics/node_posture.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/direction_node.hpp"

namespace whip {

namespace {
const Joint& handle_joint(const Model& model) {
  return model.joint[static_cast<std::size_t>(model.summary.first_whip_joint)];
}
}  // namespace

void turn_first_node(const Model& model, Eigen::Ref<Eigen::VectorXd> q, double angle) {
  const Joint& j = handle_joint(model);
  if (j.kind == JointKind::direction_first)  // by A about -y: the link along (sin A, 0, -cos A)
    q.segment<4>(j.iq) = direction_quaternion(Vec3(std::sin(angle), 0.0, -std::cos(angle)));
  else
    q[j.iq + (model.summary.spatial_whip ? 1 : 0)] = angle;  // the node's (0, -1, 0) hinge
}

bool aim_handle(const Model& model, Eigen::Ref<Eigen::VectorXd> q, const Vec3& d, std::string& why) {
  const Joint& j = handle_joint(model);
  if (j.kind == JointKind::direction_first) {
    q.segment<4>(j.iq) = direction_quaternion(d);
    return true;
  }
  const double cos_b = std::hypot(d.y(), d.z());
  if (cos_b < 1e-9) {
    why = fmt::format("phi_i puts the straight-down handle at the two-hinge singularity (beta = {:+.6f}): "
                      "expected an initial posture away from it",
                      std::asin(std::clamp(d.x(), -1.0, 1.0)));
    return false;
  }
  q[j.iq] = std::atan2(d.y(), -d.z());
  q[j.iq + 1] = std::atan2(d.x(), cos_b);  // beta in (-pi/2, pi/2)
  return true;
}

}  // namespace whip
