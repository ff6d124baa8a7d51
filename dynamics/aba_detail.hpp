// Helpers shared by the two ABA paths.
#pragma once
#include "dynamics/aba.hpp"

namespace whip::detail {

inline double armature_of(const AbaOptions& o, int i) { return o.armature ? (*o.armature)[i] : 0.0; }

// D_i <= 1e-12 m_i l_i^2 is a singular pivot: record the joint.
inline bool is_singular(const Model& model, Data& data, int i) {
  if (data.D[i] > Model::singular_pivot_ratio * model.pivot_scale[i]) return false;
  data.singular_joint = i;
  return true;
}

}  // namespace whip::detail
