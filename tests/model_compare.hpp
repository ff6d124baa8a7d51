// The largest difference between two models' parameters (structure must match):
// joint origins, axes, inertias, springs, dampers, tip and gravity.
#pragma once
#include <algorithm>
#include <limits>

#include "core/model.hpp"

namespace whip::test {

inline double max_model_difference(const Model& a, const Model& b) {
  if (a.nv != b.nv || a.parent != b.parent || a.tip_body != b.tip_body || a.planar != b.planar ||
      a.summary.arm_dof != b.summary.arm_dof || a.summary.whip_nodes != b.summary.whip_nodes ||
      a.summary.spatial_whip != b.summary.spatial_whip || a.summary.node_bodies != b.summary.node_bodies)
    return std::numeric_limits<double>::infinity();
  double d = (a.tip_offset - b.tip_offset).cwiseAbs().maxCoeff();
  d = std::max(d, (a.gravity - b.gravity).cwiseAbs().maxCoeff());
  d = std::max(d, (a.stiffness - b.stiffness).cwiseAbs().maxCoeff());
  d = std::max(d, (a.damping - b.damping).cwiseAbs().maxCoeff());
  d = std::max(d, (a.summary.hand_offset - b.summary.hand_offset).cwiseAbs().maxCoeff());
  for (int i = 0; i < a.nv; ++i) {
    const auto u = static_cast<std::size_t>(i);
    d = std::max(d, (a.joint_origin[u] - b.joint_origin[u]).cwiseAbs().maxCoeff());
    d = std::max(d, (a.axis[u] - b.axis[u]).cwiseAbs().maxCoeff());
    d = std::max(d, std::abs(a.inertia[u].mass - b.inertia[u].mass));
    d = std::max(d, (a.inertia[u].com - b.inertia[u].com).cwiseAbs().maxCoeff());
    d = std::max(d, (a.inertia[u].inertia_com - b.inertia[u].inertia_com).cwiseAbs().maxCoeff());
    d = std::max(d, (a.body_matrix[u] - b.body_matrix[u]).cwiseAbs().maxCoeff());
  }
  return d;
}

}  // namespace whip::test
