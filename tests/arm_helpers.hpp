// The spatial arm with the fitted whip's first `nodes` nodes, with the angle or
// the ball shoulder (tests of issues 32 and 37).
#pragma once
#include "core/builders.hpp"
#include "core/presets.hpp"

namespace whip::test {

inline Model spatial_arm(Shoulder shoulder, int nodes) {
  WhipSpec w = preset("fitted").whip;
  w.mass.resize(static_cast<std::size_t>(nodes));
  w.length.resize(static_cast<std::size_t>(nodes));
  w.stiffness.resize(static_cast<std::size_t>(nodes));
  w.damping.resize(static_cast<std::size_t>(nodes));
  w.spatial = true;
  w.node_radius = default_spatial_node_radius;
  ArmSpec arm;
  arm.shoulder = shoulder;
  return build_model(w, ArmKind::spatial, arm);
}

}  // namespace whip::test
