// Preallocated workspace for the dynamics algorithms. Nothing in the step path
// allocates: every buffer is sized here, once, from the model.
//
// The Data-member rule (docs/conventions.md): a member used by only one joint
// kind's or one representation's passes is sized by how many joints of that
// kind the model has (zero when none): body6 for spatial models, body3 for
// planar ones, general_rotation one per general hinge, direction one per
// direction node, ball one per ball joint.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/ball_joint.hpp"
#include "core/direction_node.hpp"
#include "core/model.hpp"
#include "core/planar.hpp"

namespace whip {

struct Data {
  explicit Data(const Model& model);

  int nv = 0;  // the model this Data was sized for (checked by the algorithms)
  // Kinematics (forward_kinematics), every model.
  std::vector<Transform> X;          // parent -> body
  std::vector<Mat3> world_rotation;  // body -> world
  std::vector<Vec3> world_position;  // body origin in the world
  std::vector<Motion> v;             // body velocities, body coordinates (energy, momentum)
  // Scratch of the passes (dynamics/representation.hpp), one representation per model.
  std::vector<SpatialBody> body6;      // size nv unless the model is planar
  std::vector<planar::Body> body3;     // size nv if the model is planar
  std::vector<Mat3> general_rotation;  // E of each general hinge (model.general_joints)
  std::vector<DirectionScratch> direction;  // each direction node's geometry (model.direction_nodes)
  std::vector<BallScratch> ball;            // each ball joint's rotation (model.ball_joints)
  Eigen::VectorXd D, u;                // ABA pivots and reduced torques
  // Outputs.
  Eigen::VectorXd qdd;
  Eigen::VectorXd tau;
  Eigen::MatrixXd M;
  Eigen::VectorXd zeros;  // a constant zero vector of size nv
  int singular_joint = -1;
};

}  // namespace whip
