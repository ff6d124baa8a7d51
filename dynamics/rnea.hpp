// Recursive Newton-Euler (inverse dynamics): the applied joint torques that
// give acceleration qdd, tau = M qdd + h(q, qd) + K q + B qd.
#pragma once
#include "core/data.hpp"
#include "core/model.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

// Result in data.tau. Wrong sizes of q, qd, qdd or data throw InputError.
const Eigen::VectorXd& rnea(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                            const VectorRef& qdd, const Vec3& base_acceleration = Vec3::Zero());

// The bias term h(q, qd) + K q + B qd = rnea(q, qd, 0).
const Eigen::VectorXd& bias_torques(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd);

}  // namespace whip
