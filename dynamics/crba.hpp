// Composite-rigid-body algorithm: the joint-space mass matrix M(q).
#pragma once
#include "core/data.hpp"
#include "core/model.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

// Result (full, symmetric) in data.M. Wrong sizes of q or data throw InputError.
const Eigen::MatrixXd& crba(const Model& model, Data& data, const VectorRef& q);

}  // namespace whip
