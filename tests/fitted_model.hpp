// The fitted whip (table 6.1) on any arm, planar or spatial, with a node radius.
#pragma once
#include "core/builders.hpp"
#include "core/presets.hpp"

namespace whip::test {

inline Model fitted_model(ArmKind arm, bool spatial, double radius) {
  WhipSpec w = preset("fitted").whip;
  w.spatial = spatial;
  w.node_radius = radius;
  return build_model(w, arm);
}

}  // namespace whip::test
