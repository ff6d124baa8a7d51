// Pieces of the Lagrangian L = T(q, qd) - V(q) that the variational integrator
// needs, each in O(n) with one velocity pass and one momentum pass:
//   p = dT/dqd = M(q) qd,   p_i = S_i . H_i
//   dT/dq_i = -S_i . (v_i x* H_i)
// with v_i the body velocity and H_i the spatial momentum of the subtree at i
// (from dS_j/dq_i = S_i x S_j and dI_b/dq_i = S_i x* I_b - I_b S_i x).
#pragma once
#include <Eigen/Core>

#include "core/data.hpp"
#include "core/model.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

// p = M(q) qd and dT/dq into preallocated vectors of size nv (else InputError).
void momentum_and_kinetic_gradient(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                                   Eigen::Ref<Eigen::VectorXd> p, Eigen::Ref<Eigen::VectorXd> dT_dq);

}  // namespace whip
