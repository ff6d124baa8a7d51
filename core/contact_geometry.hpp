// Contact geometry (issue 39): spheres and capsules fixed to bodies (or to the
// world), MuJoCo 2.2.2's static pair filter, and the soft-contact parameters
// (docs/contacts.md). A description beside the Model, never inside it: the
// contact-free engine is unchanged when no ContactModel is given.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/model.hpp"

namespace whip {

struct ContactGeom {
  enum class Shape : std::uint8_t { sphere = 2, capsule = 3 };  // MuJoCo's mjtGeom order: sphere < capsule
  Shape shape = Shape::sphere;
  int body = -1;                      // -1: the world
  Vec3 pos = Vec3::Zero();            // centre, body frame
  Vec3 axis = Vec3::UnitZ();          // capsule axis, body frame, unit
  double radius = 0.0;
  double half_length = 0.0;           // capsule: half the segment between the cap centres
  int contype = 1, conaffinity = 1;   // MuJoCo's bitmasks
  std::string name;
  // MuJoCo's geom_rbound: the bounding sphere about pos.
  double rbound() const { return shape == Shape::sphere ? radius : radius + half_length; }
};

// MuJoCo 2.2.2's defaults (condim 3, pyramidal cones, margin 0). solref is
// (timeconst, dampratio), solimp (dmin, dmax, width, midpoint, power).
struct ContactSettings {
  std::array<double, 2> friction = {1.0, 1.0};  // the two tangential coefficients (geom friction[0], twice)
  std::array<double, 2> solref = {0.02, 1.0};
  std::array<double, 5> solimp = {0.9, 0.95, 0.001, 0.5, 2.0};
  double impratio = 1.0;
  double timestep = 1e-4;  // MuJoCo's refsafe: timeconst >= 2 timestep
  int max_contacts = 128;  // scratch capacity; more in one state is a step failure
};

struct ContactModel {
  std::vector<ContactGeom> geoms;
  std::vector<std::pair<int, int>> excluded;  // body pairs (<exclude>), -1 the world
  // Each body's parent for MuJoCo's parent-child filter (the MJCF parent body's
  // representative: model.parent for a one-hinge-per-body tree); empty: model.parent.
  std::vector<int> filter_parent;
  ContactSettings settings;

  // Derived by finalize(): every geom pair that MuJoCo's filter lets through
  // (contype/conaffinity, not one body, not parent and child, not excluded),
  // as MuJoCo orders it: the lower body first, then the lower geom type first.
  std::vector<std::array<int, 2>> pairs;
  // The same grouped by body pair (the broad phase tests the bodies' bounding
  // spheres first): pairs[first .. first + count) join bodies b1 < b2.
  struct BodyPair {
    int b1 = -1, b2 = -1, first = 0, count = 0;
  };
  std::vector<BodyPair> body_pairs;
  // Each body's bounding sphere over its geoms (centre in the body frame), index body + 1 (0: the world).
  std::vector<Vec3> bound_centre;
  std::vector<double> bound_radius;
  void finalize(const Model& model);  // throws InputError on a body index out of range
};

// The authors' planar geometry for a model built from a preset: spheres of
// `node_radius` at the node masses and capsules of `link_radius` along the
// links (from each node's joint to its mass); with arm_radius > 0, spheres of
// it at the shoulder, elbow and hand and capsules of half of it along the
// limbs; a world sphere of `target_radius` at the target (0: none).
struct WhipGeometry {
  double node_radius = 0.02, link_radius = 0.01, arm_radius = 0.0294, target_radius = 0.03;
};
ContactModel whip_contact_model(const Model& model, const WhipGeometry& geometry, const Vec3* target = nullptr);

}  // namespace whip
