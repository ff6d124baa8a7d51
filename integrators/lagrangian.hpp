// Pieces of the Lagrangian L = T(q, qd) - V(q) that the variational integrator
// needs, each in O(n) with one velocity pass and one momentum pass:
//   p = dT/dqd = M(q) qd and dT/dq (dynamics/momentum.hpp).
// dV/dq is rnea(q, 0, 0, a_base): gravity (shifted by the base acceleration) and springs.
#pragma once
#include <Eigen/Core>

#include "core/data.hpp"
#include "core/model.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/momentum.hpp"  // p = M qd and dT/dq (momentum_and_kinetic_gradient)

namespace whip {

// Linear momentum sum m_i v_com_i of all bodies relative to the pivot (world
// coordinates). Runs forward_kinematics.
Vec3 relative_linear_momentum(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);

}  // namespace whip
