// Builders for the whip (planar or spatial, uniform or tapered) and the arms.
#pragma once
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/model_builder.hpp"
#include "core/size_budget.hpp"  // max_whip_nodes

namespace whip {

// How a spatial node is jointed: two hinges, (1, 0, 0) then (0, -1, 0)
// (MuJoCo's and the thesis's model; singular when the link lies along the
// first axis), or a direction node (core/direction_node.hpp; singular only at
// theta = pi).
enum class NodeJoint { hinge2, direction };
// "hinge2", "direction"; throws InputError naming the value otherwise.
NodeJoint parse_node_joint(const std::string& name);
const char* to_string(NodeJoint joint);

// An N-node whip. Node i: massless link of length l_i, point mass m_i at its
// end (optionally a solid sphere of radius r), spring k_i and damper b_i.
struct WhipSpec {
  std::vector<double> mass, length, stiffness, damping;
  double node_radius = 0.0;
  bool spatial = false;
  NodeJoint node_joint = NodeJoint::hinge2;  // spatial whips only

  static WhipSpec uniform(int nodes, double length, double mass, double stiffness, double damping);
  int nodes() const { return static_cast<int>(mass.size()); }
  double total_mass() const;
  double total_length() const;
  void validate() const;  // throws InputError naming the bad value
};

// The spatial arm's shoulder: the thesis's three hinges J1-J3 (angles; their
// gimbal at theta_2 = +-pi/2, where J1 and J3 line up), or one ball joint, a
// unit quaternion (core/ball_joint.hpp), which has no singular state.
enum class Shoulder { angles, ball };
// "angles", "ball"; throws InputError naming the value otherwise.
Shoulder parse_shoulder(const std::string& name);
const char* to_string(Shoulder shoulder);

// The axes of the thesis's shoulder hinges J1 (0, -1, 0), J2 (-1, 0, 0), J3 (0, 0, 1), in order.
inline Vec3 shoulder_axis(int k) { return k == 0 ? Vec3(0.0, -1.0, 0.0) : k == 1 ? Vec3(-1.0, 0.0, 0.0) : Vec3::UnitZ(); }
// The upper arm's rotation at the shoulder angles (J1, J2, J3): R = R(a1, J1) R(a2, J2) R(a3, J3).
inline Mat3 shoulder_rotation(const Vec3& angles) {
  return axis_rotation(shoulder_axis(0), angles[0]) * axis_rotation(shoulder_axis(1), angles[1]) *
         axis_rotation(shoulder_axis(2), angles[2]);
}

// Table 3.1 at the full precision of the authors' MuJoCo models.
struct ArmSpec {
  Shoulder shoulder = Shoulder::angles;  // the spatial arm's shoulder
  double upper_mass = 1.595, upper_length = 0.294, upper_com = 0.129;
  Vec3 upper_inertia = Vec3(0.011917, 0.011937, 0.001325);  // (Ixx, Iyy, Izz), z along the limb
  double fore_mass = 0.869, fore_length = 0.291, fore_com = 0.112;
  Vec3 fore_inertia = Vec3(0.004765, 0.004855, 0.000472);
  // The hand of the planar-wrist arm (wrist joint to the handle), de Leva's
  // (1996) male hand scaled to this arm: see HandAnthropometry, docs/wrist.md.
  double hand_mass, hand_length, hand_com;
  Vec3 hand_inertia;  // (Ixx, Iyy, Izz) about the COM, z along the hand, y the wrist's planar axis
  ArmSpec();
  void validate() const;
};

// De Leva (1996), "Adjustments to Zatsiorsky-Seluyanov's segment inertia
// parameters", J. Biomech. 29(9):1223-1230, table 4, males (also in
// data/anthropometry/de_leva_1996_hand.json, which a test compares with these).
// Hand: wrist joint centre (WJC) to the third metacarpale (MET3).
struct HandAnthropometry {
  double mass_fraction = 0.0061;       // of body mass
  double length = 0.0862;              // WJC-MET3 [m]
  double com_fraction = 0.7900;        // from WJC
  double r_sagittal = 0.628;           // radii of gyration / length: about the antero-posterior axis,
  double r_transverse = 0.513;         // the medio-lateral axis (flexion-extension),
  double r_longitudinal = 0.401;       // the long axis
  double upper_arm_mass_fraction = 0.0271, forearm_mass_fraction = 0.0162;
  double forearm_length = 0.2689;      // EJC-WJC [m]
};
// The hand scaled to `arm` (table 3.1): body mass M = (upper + fore mass) /
// (their de Leva fractions), length ratio s = fore_length / de Leva's forearm;
// m = f M, L = s L_deLeva, COM = c L, I = m (r L)^2 with flexion-extension
// (r_transverse) about the planar hinge axis y, r_sagittal about x.
void scale_hand(ArmSpec& arm, const HandAnthropometry& source = HandAnthropometry{});

// planar-wrist: the planar arm and a third planar joint (the wrist) carrying the hand.
enum class ArmKind { none, planar, spatial, planar_wrist };
// planar or planar-wrist: the arms in the x-z plane (a planar whip).
inline bool is_planar_arm(ArmKind kind) { return kind == ArmKind::planar || kind == ArmKind::planar_wrist; }
// The arm's joints: 0 (none), 2 (planar), 3 (planar-wrist), 4 (spatial).
inline int arm_dof(ArmKind kind) {
  return kind == ArmKind::planar ? 2 : kind == ArmKind::planar_wrist ? 3 : kind == ArmKind::spatial ? 4 : 0;
}

// Spatial whips default to the authors' sphere radius.
constexpr double default_spatial_node_radius = 0.012;

// Adds the whip below `parent` (at `origin` in its frame). With `handle_free`,
// the first joint (pair) has k = b = 0. Returns the last node's body.
int add_whip(ModelBuilder& builder, const WhipSpec& whip, int parent, const Vec3& origin, bool handle_free);
// Adds the arm at the world origin. Returns the last arm body: the forearm (the
// hand is at (0, 0, -fore_length) in its frame) or, planar-wrist, the hand body
// (the handle at (0, 0, -hand_length)); summary.hand_offset is that point.
int add_arm(ModelBuilder& builder, ArmKind kind, const ArmSpec& arm);

// Whip from a fixed pivot at the origin (arm none), or hanging from the hand.
Model build_model(const WhipSpec& whip, ArmKind arm, const ArmSpec& arm_spec = ArmSpec{});

}  // namespace whip
