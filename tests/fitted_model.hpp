// The fitted whip (table 6.1), read from its preset (data/presets/fitted.json,
// the only place its numbers are written): its node, N-node copies, and the
// whip on any arm, planar or spatial, with a node radius.
#pragma once
#include "core/builders.hpp"
#include "core/presets.hpp"

namespace whip::test {

// One node of the fitted whip: link length l, mass m, spring k, damper b.
struct FittedNode {
  double l, m, k, b;
};
inline FittedNode fitted_node() {
  const WhipSpec w = preset("fitted").whip;
  return {w.length.front(), w.mass.front(), w.stiffness.front(), w.damping.front()};
}

// A uniform planar whip of `nodes` fitted-whip nodes (the preset has 25).
inline WhipSpec fitted_spec(int nodes) {
  const FittedNode f = fitted_node();
  return WhipSpec::uniform(nodes, f.l, f.m, f.k, f.b);
}

inline Model fitted_model(ArmKind arm, bool spatial, double radius) {
  WhipSpec w = preset("fitted").whip;
  w.spatial = spatial;
  w.node_radius = radius;
  return build_model(w, arm);
}

}  // namespace whip::test
