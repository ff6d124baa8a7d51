// The immutable multibody model: a tree of bodies, each attached to its parent
// by one revolute hinge. A spatial whip node is two hinges at one point with a
// massless body between them.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/axis_aligned.hpp"
#include "core/planar.hpp"
#include "core/spatial.hpp"

namespace whip {

// What the model describes, for reports and for the task layers above.
struct ModelSummary {
  int arm_dof = 0;           // 0 (fixed pivot), 2 (planar arm) or 4 (spatial arm)
  int whip_nodes = 0;        // N
  bool spatial_whip = false; // 2 DOF per node
  int first_whip_joint = 0;  // index of the handle joint
  double whip_mass = 0.0;
  double whip_length = 0.0;
  double arm_mass = 0.0;
  double node_radius = 0.0;
  std::vector<int> node_bodies;  // the body carrying each node mass, proximal first
  std::vector<int> arm_bodies;   // the upper arm and forearm bodies (if any)
  Vec3 hand_offset = Vec3::Zero();  // the hand (whip attachment) in the forearm frame
};

// Planar data in the x-z plane, filled when every hinge is about (0, -1, 0).
// 2-D coordinates are (x, z); angles are about -y, so (x, z, -y) is right-handed.
struct PlanarModel {
  std::vector<Eigen::Vector2d> placement;  // joint origin in the parent frame
  std::vector<Eigen::Vector2d> com;
  std::vector<double> mass;
  std::vector<double> inertia_com;  // about -y (= Iyy)
  std::vector<Eigen::Matrix3d> body_matrix;  // 3x3 planar inertia, cached
  std::vector<planar::Sym3> body_sym;         // the same, upper triangle
  Eigen::Vector2d gravity = Eigen::Vector2d::Zero();
};

struct Model {
  int nv = 0;                       // = number of bodies = number of hinges
  std::vector<int> parent;          // -1 is the world
  // Every body frame is aligned with its parent's at q = 0, so a placement is
  // just the joint origin in the parent frame; any hinge tree fits this form.
  std::vector<Vec3> joint_origin;
  std::vector<Vec3> axis;           // unit hinge axis (same in parent and body frame)
  std::vector<int> axis_index;      // k when axis = +-e_k, else -1
  std::vector<int> origin_axis;     // k when joint_origin = d e_k, else -1
  std::vector<Mat6> body_matrix;    // 6x6 inertia of each body, cached
  std::vector<Inertia> inertia;     // body inertia, in the body frame
  Eigen::VectorXd stiffness;        // k_i, rest angle 0
  Eigen::VectorXd damping;          // b_i
  std::vector<double> pivot_scale;  // m_i l_i^2: singularity threshold scale
  std::vector<std::string> joint_names;
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);

  int tip_body = -1;          // the last point mass
  Vec3 tip_offset = Vec3::Zero();

  bool planar = false;
  PlanarModel planar_model;
  // Set when every hinge is about +-e_k and every origin is 0 or on an axis.
  bool axis_aligned = false;
  std::vector<AxisJoint> axis_joint;
  std::vector<SymInertia6> body_sym;
  ModelSummary summary;

  // D_i <= singular_pivot_ratio * pivot_scale_i in ABA is a singular state.
  static constexpr double singular_pivot_ratio = 1e-12;
};

}  // namespace whip
