// Preallocated workspace for the dynamics algorithms. Nothing in the step path
// allocates: every buffer is sized here, once, from the model.
//
// The Data-member rule (docs/conventions.md): a member used by only one joint
// kind's or one representation's passes is sized by how many joints of that
// kind the model has (zero when none): body6 for spatial models, body3 for
// planar ones, general_rotation one per general hinge, direction one per
// direction node, ball one per ball joint.
//
// Stages (issue 32 item 4; MuJoCo's mj_fwdPosition -> mj_fwdVelocity, Pinocchio's
// forwardKinematics then algorithms on the filled Data): position_stage fills
// the kinematics (X, world_rotation, world_position) of a configuration,
// velocity_stage then the body velocities v (dynamics/kinematics.hpp). The
// stamp (stage, state) says which stage is valid and for which state of the
// caller (an integrator's state_id): a reader asks holds(stage, state), or
// require_stage, so it never reads a stale one. Every other algorithm writing
// X, world_* or v (forward_kinematics, body_velocities, energy, ...) marks
// them as of no particular state (unnamed_state).
#pragma once
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/ball_joint.hpp"
#include "core/direction_node.hpp"
#include "core/model.hpp"
#include "core/planar.hpp"

namespace whip {

enum class Stage : int { none = 0, position = 1, velocity = 2 };
const char* to_string(Stage stage);  // "none", "position", "velocity"

struct Data {
  explicit Data(const Model& model);

  // The stamp: `stage` and every stage before it hold the kinematics of `state`.
  static constexpr std::uint64_t unnamed_state = ~std::uint64_t{0};
  Stage stage = Stage::none;
  std::uint64_t state = unnamed_state;
  bool holds(Stage s, std::uint64_t of) const { return state == of && stage >= s; }
  void stamp(Stage s, std::uint64_t of) {
    stage = s;
    state = of;
  }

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
