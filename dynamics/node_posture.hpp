// Whip postures that depend on the node joint (hinge, hinge2 or direction
// node), so that the task and the front ends set them without knowing it.
#pragma once
#include <string>

#include <Eigen/Core>

#include "core/model.hpp"

namespace whip {

// The first node turned by `angle` about -y (towards +x) from its rest
// direction: the node's (0, -1, 0) hinge, or a direction node's rotation.
void turn_first_node(const Model& model, Eigen::Ref<Eigen::VectorXd> q, double angle);

// The handle's node joint set so that its link points along the unit d, given in
// the frame of the body it hangs from (every later node continues it). For a
// hinge2 node the link direction is Rx(a) R_{-y}(b) (0, 0, -1) = (sin b, cos b sin a,
// -cos b cos a); false, with `why`, at its singularity cos b = 0.
bool aim_handle(const Model& model, Eigen::Ref<Eigen::VectorXd> q, const Vec3& d, std::string& why);

}  // namespace whip
