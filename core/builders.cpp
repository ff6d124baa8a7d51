#include "core/builders.hpp"

#include <cmath>
#include <numeric>

#include <fmt/format.h>

namespace whip {
namespace {

const Vec3 kPlanarAxis(0.0, -1.0, 0.0);

// Model values are bounded by the size budget (max_model_value), so that derived constants stay finite.
void check_positive(double x, const std::string& what) {
  if (!std::isfinite(x) || x < min_model_value || x > max_model_value)
    throw InputError(fmt::format("{} = {}: expected a finite number {:g} <= x <= {:g}", what, x, min_model_value,
                                 max_model_value));
}
void check_non_negative(double x, const std::string& what) {
  if (!std::isfinite(x) || x < 0.0 || (x > 0.0 && x < min_model_value) || x > max_model_value)
    throw InputError(fmt::format("{} = {}: expected 0 or a finite number {:g} <= x <= {:g}", what, x,
                                 min_model_value, max_model_value));
}

Inertia node_inertia(double mass, double length, double radius) {
  Inertia I;
  I.mass = mass;
  I.com = Vec3(0.0, 0.0, -length);
  I.inertia_com = Mat3::Identity() * (0.4 * mass * radius * radius);  // solid sphere
  return I;
}

Inertia limb_inertia(double mass, double com, const Vec3& principal) {
  Inertia I;
  I.mass = mass;
  I.com = Vec3(0.0, 0.0, -com);
  I.inertia_com = principal.asDiagonal();
  return I;
}

}  // namespace

NodeJoint parse_node_joint(const std::string& name) {
  if (name == "hinge2") return NodeJoint::hinge2;
  if (name == "direction") return NodeJoint::direction;
  throw InputError(fmt::format("node joint '{}' is unknown: expected hinge2 or direction", name));
}

const char* to_string(NodeJoint joint) { return joint == NodeJoint::direction ? "direction" : "hinge2"; }

Shoulder parse_shoulder(const std::string& name) {
  if (name == "angles") return Shoulder::angles;
  if (name == "ball") return Shoulder::ball;
  throw InputError(fmt::format("shoulder '{}' is unknown: expected angles or ball", name));
}

const char* to_string(Shoulder shoulder) { return shoulder == Shoulder::ball ? "ball" : "angles"; }

WhipSpec WhipSpec::uniform(int nodes, double length, double mass, double stiffness, double damping) {
  if (nodes < 1) throw InputError(fmt::format("nodes = {}: expected N >= 1", nodes));
  WhipSpec w;
  const auto n = static_cast<std::size_t>(nodes);
  w.mass.assign(n, mass);
  w.length.assign(n, length);
  w.stiffness.assign(n, stiffness);
  w.damping.assign(n, damping);
  return w;
}

double WhipSpec::total_mass() const { return std::accumulate(mass.begin(), mass.end(), 0.0); }
double WhipSpec::total_length() const { return std::accumulate(length.begin(), length.end(), 0.0); }

void WhipSpec::validate() const {
  const std::size_t n = mass.size();
  if (n < 1) throw InputError("nodes = 0: expected N >= 1");
  if (length.size() != n || stiffness.size() != n || damping.size() != n)
    throw InputError(fmt::format("per-node vectors have sizes m:{} l:{} k:{} b:{}: expected all equal to N", n,
                                 length.size(), stiffness.size(), damping.size()));
  for (std::size_t i = 0; i < n; ++i) {
    check_positive(mass[i], fmt::format("node {} mass", i + 1));
    check_positive(length[i], fmt::format("node {} length", i + 1));
    check_non_negative(stiffness[i], fmt::format("node {} stiffness", i + 1));
    check_non_negative(damping[i], fmt::format("node {} damping", i + 1));
  }
  check_non_negative(node_radius, "node radius");
  if (node_joint == NodeJoint::direction && !spatial)
    throw InputError("node joint = direction with a planar whip: expected a spatial whip");
}

void scale_hand(ArmSpec& arm, const HandAnthropometry& h) {
  const double body_mass = (arm.upper_mass + arm.fore_mass) / (h.upper_arm_mass_fraction + h.forearm_mass_fraction);
  const double length_ratio = arm.fore_length / h.forearm_length;
  arm.hand_mass = h.mass_fraction * body_mass;
  arm.hand_length = length_ratio * h.length;
  arm.hand_com = h.com_fraction * arm.hand_length;
  const auto moment = [&](double r) { return arm.hand_mass * (r * arm.hand_length) * (r * arm.hand_length); };
  arm.hand_inertia = Vec3(moment(h.r_sagittal), moment(h.r_transverse), moment(h.r_longitudinal));
}

ArmSpec::ArmSpec() { scale_hand(*this); }

void ArmSpec::validate() const {
  check_positive(upper_mass, "upper-arm mass");
  check_positive(upper_length, "upper-arm length");
  check_non_negative(upper_com, "upper-arm COM distance");
  check_positive(fore_mass, "forearm mass");
  check_positive(fore_length, "forearm length");
  check_non_negative(fore_com, "forearm COM distance");
  for (int k = 0; k < 3; ++k) {
    check_non_negative(upper_inertia[k], "upper-arm principal inertia");
    check_non_negative(fore_inertia[k], "forearm principal inertia");
    check_non_negative(hand_inertia[k], "hand principal inertia");
  }
  check_non_negative(hand_mass, "hand mass");
  check_non_negative(hand_length, "hand length");
  check_non_negative(hand_com, "hand COM distance");
}

int add_whip(ModelBuilder& builder, const WhipSpec& whip, int parent, const Vec3& origin, bool handle_free) {
  whip.validate();
  ModelSummary& s = builder.summary();
  s.whip_nodes = whip.nodes();
  s.spatial_whip = whip.spatial;
  s.direction_nodes = whip.spatial && whip.node_joint == NodeJoint::direction;
  s.first_whip_joint = builder.size();
  s.whip_mass = whip.total_mass();
  s.whip_length = whip.total_length();
  s.node_radius = whip.node_radius;
  s.node_bodies.clear();
  Vec3 at = origin;
  for (int i = 0; i < whip.nodes(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    const bool free = handle_free && i == 0;
    const double k = free ? 0.0 : whip.stiffness[u];
    const double b = free ? 0.0 : whip.damping[u];
    const double scale = whip.mass[u] * whip.length[u] * whip.length[u];
    HingeSpec h;
    h.origin = at;
    h.stiffness = k;
    h.damping = b;
    h.pivot_scale = scale;
    h.parent = parent;
    if (s.direction_nodes) {
      DirectionNodeSpec d;
      d.parent = parent;
      d.origin = at;
      d.body = node_inertia(whip.mass[u], whip.length[u], whip.node_radius);
      d.stiffness = k;
      d.damping = b;
      d.pivot_scale = scale;
      d.name = fmt::format("node {}", i + 1);
      parent = builder.add_direction_node(d);
      s.node_bodies.push_back(parent);
      at = Vec3(0.0, 0.0, -whip.length[u]);
      continue;
    }
    if (whip.spatial) {  // hinge about (1, 0, 0), then (0, -1, 0) at the same point
      h.axis = Vec3(1.0, 0.0, 0.0);
      h.name = fmt::format("node {} x", i + 1);
      h.parent = builder.add_hinge(h);
      h.origin = Vec3::Zero();
    }
    h.axis = kPlanarAxis;
    h.body = node_inertia(whip.mass[u], whip.length[u], whip.node_radius);
    h.name = whip.spatial ? fmt::format("node {} y", i + 1) : fmt::format("node {}", i + 1);
    parent = builder.add_hinge(h);
    s.node_bodies.push_back(parent);
    at = Vec3(0.0, 0.0, -whip.length[u]);
  }
  builder.set_tip(parent, at);
  return parent;
}

int add_arm(ModelBuilder& builder, ArmKind kind, const ArmSpec& arm) {
  arm.validate();
  ModelSummary& s = builder.summary();
  const double upper_scale = arm.upper_mass * arm.upper_length * arm.upper_length;
  const double fore_scale = arm.fore_mass * arm.fore_length * arm.fore_length;
  HingeSpec h;
  h.pivot_scale = upper_scale;
  int parent = -1;
  const Inertia upper_body = limb_inertia(arm.upper_mass, arm.upper_com, arm.upper_inertia);
  if (kind == ArmKind::spatial && arm.shoulder == Shoulder::ball) {  // one ball joint carries the upper arm
    BallJointSpec b;
    b.body = upper_body;
    b.pivot_scale = upper_scale;
    b.name = "shoulder";
    parent = builder.add_ball_joint(b);
    s.ball_shoulder = true;
  } else if (kind == ArmKind::spatial) {  // J1 (0,-1,0), J2 (-1,0,0), then J3 (0,0,1) carries the upper arm
    h.axis = shoulder_axis(0);
    h.name = "shoulder J1";
    h.parent = builder.add_hinge(h);
    h.axis = shoulder_axis(1);
    h.name = "shoulder J2";
    h.parent = builder.add_hinge(h);
    h.axis = shoulder_axis(2);
    h.name = "shoulder J3";
  } else {
    h.axis = kPlanarAxis;
    h.name = "shoulder";
  }
  if (parent < 0) {
    h.body = upper_body;
    parent = builder.add_hinge(h);
  }
  const int upper = parent;

  HingeSpec e;
  e.parent = parent;
  e.origin = Vec3(0.0, 0.0, -arm.upper_length);
  e.axis = kPlanarAxis;
  e.body = limb_inertia(arm.fore_mass, arm.fore_com, arm.fore_inertia);
  e.pivot_scale = fore_scale;
  e.name = "elbow";
  const int fore = builder.add_hinge(e);
  s.arm_mass = arm.upper_mass + arm.fore_mass;
  s.arm_bodies = {upper, fore};
  s.hand_offset = Vec3(0.0, 0.0, -arm.fore_length);
  if (kind == ArmKind::planar_wrist) {  // the wrist at the forearm's end; the handle at the hand's
    HingeSpec w;
    w.parent = fore;
    w.origin = s.hand_offset;
    w.axis = kPlanarAxis;
    w.body = limb_inertia(arm.hand_mass, arm.hand_com, arm.hand_inertia);
    const double hand_scale = arm.hand_mass * arm.hand_length * arm.hand_length + arm.hand_inertia.y();
    w.pivot_scale = hand_scale > 0.0 ? hand_scale : fore_scale;  // a hand with no inertia is singular
    w.name = "wrist";
    s.arm_bodies.push_back(builder.add_hinge(w));
    s.arm_mass += arm.hand_mass;
    s.hand_offset = Vec3(0.0, 0.0, -arm.hand_length);
  }
  s.arm_dof = builder.size();
  return s.arm_bodies.back();
}

Model build_model(const WhipSpec& whip, ArmKind arm, const ArmSpec& arm_spec) {
  ModelBuilder builder;
  if (arm == ArmKind::none) {
    add_whip(builder, whip, -1, Vec3::Zero(), false);
  } else {
    if (arm == ArmKind::spatial && !whip.spatial)
      throw InputError("arm = spatial with a planar whip: expected a spatial whip");
    if (is_planar_arm(arm) && whip.spatial)
      throw InputError(fmt::format("arm = {} with a spatial whip: expected a planar whip or arm = spatial",
                                   arm == ArmKind::planar ? "planar" : "planar-wrist"));
    if (arm_spec.shoulder == Shoulder::ball && arm != ArmKind::spatial)
      throw InputError(fmt::format("shoulder = ball with arm = {}: expected arm = spatial",
                                   arm == ArmKind::planar ? "planar" : "planar-wrist"));
    const int hand = add_arm(builder, arm, arm_spec);
    const Vec3 handle = builder.summary().hand_offset;
    add_whip(builder, whip, hand, handle, true);
  }
  return builder.build();
}

}  // namespace whip
