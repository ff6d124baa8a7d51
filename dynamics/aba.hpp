// Articulated-body algorithm (forward dynamics, O(n)):
//   qdd = (M + diag(armature))^-1 (tau - K q - B qd - h(q, qd)).
// The passive spring and damper torques -K q - B qd are part of the dynamics.
#pragma once
#include <Eigen/Core>

#include "core/data.hpp"
#include "core/model.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

enum class Status { ok, singular };

struct AbaOptions {
  const Eigen::VectorXd* armature = nullptr;     // per-joint term added to D_i (e.g. h * b_i), size nv
  Vec3 base_acceleration = Vec3::Zero();         // prescribed linear acceleration of the pivot
};

// Result in data.qdd. A pivot D_i <= 1e-12 * m_i l_i^2 returns Status::singular
// with data.singular_joint set; data.qdd is then not a result. q, qd, tau (and
// the armature) of the wrong size, or a Data of another model, throw InputError.
Status aba(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
           const AbaOptions& options = {});

}  // namespace whip
