// Preallocated workspace for the dynamics algorithms. Nothing in the step path
// allocates: every buffer is sized here, once, from the model.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/model.hpp"
#include "core/planar.hpp"

namespace whip {

struct Data {
  explicit Data(const Model& model);

  // Kinematics (forward_kinematics).
  std::vector<Transform> X;       // parent -> body
  std::vector<Mat3> world_rotation;  // body -> world
  std::vector<Vec3> world_position;  // body origin in the world
  // Velocities and accelerations of the bodies, in body coordinates.
  std::vector<Motion> v, a, c;
  std::vector<Force> f;
  // ABA scratch.
  std::vector<Mat6> IA;
  std::vector<Force> pA;
  std::vector<Vec6> U;
  Eigen::VectorXd D, u;
  std::vector<AxisAbaBody> aba6;  // axis-aligned path
  // Planar scratch.
  std::vector<planar::Transform> X2;
  std::vector<planar::AbaScratch> aba2;
  std::vector<Eigen::Matrix3d> IA2;
  std::vector<Eigen::Vector3d> v2, a2, c2, pA2, U2;
  // Outputs.
  Eigen::VectorXd qdd;
  Eigen::VectorXd tau;
  Eigen::MatrixXd M;
  Eigen::VectorXd zeros;  // a constant zero vector of size nv
  int singular_joint = -1;
};

}  // namespace whip
