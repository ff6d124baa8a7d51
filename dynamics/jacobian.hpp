// Translational Jacobians, centre of mass and subtree masses.
#pragma once
#include <vector>

#include "core/data.hpp"
#include "core/model.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// d(point)/dq for `local` in `body`, after forward_kinematics. J must be 3 x nv;
// columns of joints that do not move the body are zero.
void point_jacobian(const Model& model, const Data& data, int body, const Vec3& local, PointJacobian& J);

// Mass of each body plus everything below it.
std::vector<double> subtree_masses(const Model& model);
// Centre of mass of the whole model, after forward_kinematics.
Vec3 center_of_mass(const Model& model, const Data& data);
double total_mass(const Model& model);

}  // namespace whip
