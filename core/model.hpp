// The immutable multibody model: a tree of bodies, each attached to its parent
// by one revolute hinge or one part of a direction node. A spatial whip node is
// two hinges at one point with a massless body between them (hinge2), or a
// direction node (core/direction_node.hpp): configuration a unit quaternion
// (nq = 4), velocity the two rates perpendicular to the link (nv = 2),
// carried by the same two bodies, so nq != nv for such models.
//
// One description of the tree (parent, joint origin, axis, inertia, spring,
// damper); everything derived from it (joint kinds, inertia matrices, the
// planar form, symmetric blocks) is computed once by derive_constants() when
// the model is built, as mj_setConst does in MuJoCo. Callers read the fields
// through const references: a field cannot be changed after build(), so the
// derived data cannot go stale (tests/test_model_readonly.cpp).
#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/axis_aligned.hpp"
#include "core/constants.hpp"
#include "core/planar.hpp"
#include "core/spatial.hpp"

namespace whip {

// What the model describes, for reports and for the task layers above.
struct ModelSummary {
  int arm_dof = 0;           // 0 (fixed pivot), 2 (planar arm), 3 (planar-wrist arm) or 4 (spatial arm)
  int whip_nodes = 0;        // N
  bool spatial_whip = false; // 2 DOF per node
  int first_whip_joint = 0;  // index of the handle joint
  bool direction_nodes = false;  // the spatial nodes are direction nodes, not hinge2
  bool ball_shoulder = false;    // the spatial arm's shoulder is a ball joint (core/ball_joint.hpp), not J1-J3
  double whip_mass = 0.0;
  double whip_length = 0.0;
  double arm_mass = 0.0;
  double node_radius = 0.0;
  std::vector<int> node_bodies;  // the body carrying each node mass, proximal first
  std::vector<int> arm_bodies;   // the upper arm, forearm (and, planar-wrist, hand) bodies, if any
  Vec3 hand_offset = Vec3::Zero();  // the whip attachment (handle) in the last arm body's frame
};

// The closed set of joint kinds: one enum for the tree (what joins a body to its
// parent) and for the derived, specialised kind the passes switch over
// (dynamics/joint_traits.hpp holds one traits type each). A tree says `hinge`;
// derive_constants() specialises a hinge about +-e_K with its origin at the
// parent's origin (T = -1) or on e_T to axis_hinge(K, T) = 4 K + T + 1 (0 .. 11),
// and keeps any other hinge as general_hinge. A direction node is two bodies
// (the first, massless, carries the node's rotation R(Q) and the rate about body
// x; the second the rate about body -y); a ball joint three (the first carries
// R(Q) and the rate about body x, the second body y, the third, which carries the
// joint's body, body z).
enum class JointKind : std::uint8_t {
  // axis_hinge(K, T): about +-e_K, origin at the parent's origin or on e_T (x, y, z).
  hinge_x, hinge_x_on_x, hinge_x_on_y, hinge_x_on_z,
  hinge_y, hinge_y_on_x, hinge_y_on_y, hinge_y_on_z,
  hinge_z, hinge_z_on_x, hinge_z_on_y, hinge_z_on_z,
  general_hinge,  // any unit axis, any origin: nq = nv = 1
  hinge = general_hinge,  // in a tree: one rotation angle about a fixed axis
  direction_first,   // nq = 4 (Q), nv = 1
  direction_second,  // nq = 0 (it reads the first's Q), nv = 1
  ball_first,        // nq = 4 (Q), nv = 1 (the body rate about x)
  ball_second,       // nq = 0, nv = 1 (about y)
  ball_third,        // nq = 0, nv = 1 (about z)
};
constexpr JointKind axis_hinge(int K, int T) { return static_cast<JointKind>(4 * K + T + 1); }
static_assert(axis_hinge(2, 2) == JointKind::hinge_z_on_z && axis_hinge(1, -1) == JointKind::hinge_y);

// Per-joint constants, derived from the tree by derive_constants().
struct Joint {
  JointKind kind = JointKind::general_hinge;  // the specialised kind
  bool massless = false;  // the body carries no inertia (e.g. between a node's two hinges)
  bool sprung = false;    // k != 0 (a direction node: then singular at theta = pi)
  int nq = 1;             // numbers of q this joint owns (4, 0 for the direction parts)
  int iq = 0, iv = 0;     // first index in q and in qd (a direction node's second part: its first's iq)
  int slot = -1;          // index among the joints of its kind that need Data storage
                          // (general hinges; direction nodes, both parts sharing one; ball joints, all three)
  double sign = 1.0;      // axis = sign e_K (axis hinges)
  double offset = 0.0;    // origin = offset e_T (axis hinges)
  int origin_axis = -1;   // k when the origin is d e_k (any kind), else -1
  Vec3 axis = Vec3::UnitX();
  Vec3 origin = Vec3::Zero();
};

// Planar form in the x-z plane, filled when every hinge is about (0, -1, 0).
// 2-D coordinates are (x, z); angles are about -y, so (x, z, -y) is right-handed.
struct PlanarModel {
  std::vector<Eigen::Vector2d> placement;  // joint origin in the parent frame
  std::vector<Eigen::Matrix3d> body_matrix;  // 3x3 planar inertia
  std::vector<planar::Sym3> body_sym;         // the same, upper triangle
  Eigen::Vector2d gravity = Eigen::Vector2d::Zero();
};

// The fields of a model: what ModelBuilder fills (the tree) and what
// derive_constants() computes from it.
struct ModelFields {
  // The tree.
  int nv = 0;                       // = number of bodies = number of hinges
  int nq = 0;                       // = nv for hinge trees; + 2 per direction node (derived)
  std::vector<JointKind> joint_type;  // hinge unless a direction node's part
  std::vector<int> parent;          // -1 is the world; parents precede children
  // Every body frame is aligned with its parent's at q = 0, so a placement is
  // just the joint origin in the parent frame; any hinge tree fits this form.
  std::vector<Vec3> joint_origin;
  std::vector<Vec3> axis;           // unit hinge axis (same in parent and body frame)
  std::vector<Inertia> inertia;     // body inertia, in the body frame
  Eigen::VectorXd stiffness;        // k_i, rest angle 0
  Eigen::VectorXd damping;          // b_i
  std::vector<double> pivot_scale;  // m_i l_i^2: singularity threshold scale
  std::vector<std::string> joint_names;
  Vec3 gravity = Vec3(0.0, 0.0, -standard_gravity);
  int tip_body = -1;                // the last point mass
  Vec3 tip_offset = Vec3::Zero();
  ModelSummary summary;

  // Derived (derive_constants).
  std::vector<Joint> joint;
  int general_joints = 0;           // joints of kind general_hinge
  int direction_nodes = 0;          // direction nodes (two bodies each)
  int ball_joints = 0;              // ball joints (three bodies each)
  bool axis_aligned = false;        // no general hinge
  std::vector<Mat6> body_matrix;    // 6x6 inertia of each body
  std::vector<SymInertia6> body_sym;  // the same as symmetric blocks
  bool planar = false;              // every hinge about (0, -1, 0) in the x-z plane
  PlanarModel planar_model;         // filled when planar
};

// Every derived quantity of the model, from the tree: the one place they are computed.
void derive_constants(ModelFields& m);

class Model {
  ModelFields f_;  // first: the references below bind to it

 public:
  Model() = default;
  explicit Model(ModelFields fields) : f_(std::move(fields)) { derive_constants(f_); }
  Model(const Model& o) : f_(o.f_) {}
  Model(Model&& o) noexcept : f_(std::move(o.f_)) {}
  Model& operator=(const Model& o) {
    f_ = o.f_;
    return *this;
  }
  Model& operator=(Model&& o) noexcept {
    f_ = std::move(o.f_);
    return *this;
  }

  // Some joint's q is a quaternion (direction nodes, ball joints): q is stepped on the rotations.
  bool has_rotations() const { return f_.direction_nodes > 0 || f_.ball_joints > 0; }

  // Read-only views of the fields (see ModelFields).
  const int& nv = f_.nv;
  const int& nq = f_.nq;
  const std::vector<JointKind>& joint_type = f_.joint_type;
  const std::vector<int>& parent = f_.parent;
  const std::vector<Vec3>& joint_origin = f_.joint_origin;
  const std::vector<Vec3>& axis = f_.axis;
  const std::vector<Inertia>& inertia = f_.inertia;
  const Eigen::VectorXd& stiffness = f_.stiffness;
  const Eigen::VectorXd& damping = f_.damping;
  const std::vector<double>& pivot_scale = f_.pivot_scale;
  const std::vector<std::string>& joint_names = f_.joint_names;
  const Vec3& gravity = f_.gravity;
  const int& tip_body = f_.tip_body;
  const Vec3& tip_offset = f_.tip_offset;
  const ModelSummary& summary = f_.summary;
  const std::vector<Joint>& joint = f_.joint;
  const int& general_joints = f_.general_joints;
  const int& direction_nodes = f_.direction_nodes;
  const int& ball_joints = f_.ball_joints;
  const bool& axis_aligned = f_.axis_aligned;
  const std::vector<Mat6>& body_matrix = f_.body_matrix;
  const std::vector<SymInertia6>& body_sym = f_.body_sym;
  const bool& planar = f_.planar;
  const PlanarModel& planar_model = f_.planar_model;

  const ModelFields& fields() const { return f_; }
  // A copy of the tree with one change goes through a new Model, which derives again.

  // D_i <= singular_pivot_ratio * pivot_scale_i in ABA is a singular state.
  static constexpr double singular_pivot_ratio = 1e-12;
  // A sprung direction node with 1 + cos(theta) <= this (theta the angle between
  // its link and its parent's) is singular: theta = pi, where its spring's axis is undefined.
  static constexpr double singular_direction = 1e-10;
};

}  // namespace whip
