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

// Table 3.1 at the full precision of the authors' MuJoCo models.
struct ArmSpec {
  double upper_mass = 1.595, upper_length = 0.294, upper_com = 0.129;
  Vec3 upper_inertia = Vec3(0.011917, 0.011937, 0.001325);  // (Ixx, Iyy, Izz), z along the limb
  double fore_mass = 0.869, fore_length = 0.291, fore_com = 0.112;
  Vec3 fore_inertia = Vec3(0.004765, 0.004855, 0.000472);
  void validate() const;
};

enum class ArmKind { none, planar, spatial };

// Spatial whips default to the authors' sphere radius.
constexpr double default_spatial_node_radius = 0.012;

// Adds the whip below `parent` (at `origin` in its frame). With `handle_free`,
// the first joint (pair) has k = b = 0. Returns the last node's body.
int add_whip(ModelBuilder& builder, const WhipSpec& whip, int parent, const Vec3& origin, bool handle_free);
// Adds the arm at the world origin. Returns the forearm body (the hand is at
// (0, 0, -fore_length) in its frame).
int add_arm(ModelBuilder& builder, ArmKind kind, const ArmSpec& arm);

// Whip from a fixed pivot at the origin (arm none), or hanging from the hand.
Model build_model(const WhipSpec& whip, ArmKind arm, const ArmSpec& arm_spec = ArmSpec{});

}  // namespace whip
