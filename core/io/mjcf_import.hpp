// MJCF (MuJoCo's XML) import of the models this engine describes: an arm of 0,
// 2 or 4 hinges and a whip of point masses (optionally solid spheres) on
// massless links (docs/mjcf-import.md). Two passes: parse_mjcf_tree reads the
// supported subset into a hinge tree, naming the element of anything that
// would change the dynamics and that the engine cannot model; import_mjcf
// recognises the arm and the whip in it. Contacts are dropped with one
// warning (an error when strict). Visual attributes are ignored.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/constants.hpp"
#include "core/presets.hpp"

namespace whip {

struct MjcfImportOptions {
  std::optional<int> arm_joints;  // the hinges before the whip; default: those of bodies named like an arm
  bool strict = false;            // contacts are an error, not a warning
};

// One hinge of the file, parents first. The hinges of one MJCF body share its
// origin: the first sits at the body's pos, the others at 0, and only the last
// carries the body's inertia (the others are massless), as core/io/mjcf.hpp writes them.
struct MjcfHinge {
  std::string joint, body;  // MJCF names (a generated one when the file has none)
  int parent = -1;          // hinge index, -1 the world
  Vec3 origin = Vec3::Zero();
  Vec3 axis = Vec3(0.0, 0.0, 1.0);  // unit
  double stiffness = 0.0, damping = 0.0;
  Inertia inertia;
  double sphere_radius = -1.0;  // the radius when the inertia is one sphere geom's, else -1
};

struct MjcfTree {
  std::vector<MjcfHinge> hinges;
  Vec3 gravity = Vec3(0.0, 0.0, -standard_gravity);
  // The tip: a site or geom named like "tip", else the last body's geom.
  int tip_hinge = -1;
  Vec3 tip_offset = Vec3::Zero();
  std::string tip_name;
  bool tip_is_site = false;
  std::optional<Vec3> target;  // a world site, geom or body named like "target"
  int contact_geoms = 0, contact_pairs = 0;  // what a MuJoCo run would collide
  std::string model_name;
};

// Throws InputError naming the element (and the file) for malformed XML, an
// element or attribute value that changes the dynamics but is not modelled
// (a non-hinge joint, a rotated frame, armature, limits, equality, tendons,
// servo actuators, ...) or a moving body without mass.
MjcfTree parse_mjcf_tree(const std::string& xml, const std::string& source);

struct MjcfImport {
  ModelConfig config;
  std::vector<std::string> joint_names;  // the MJCF joint of each of our joints, in our order
  MjcfTree tree;
  std::string warning;  // empty, or the one line about dropped contacts
};

MjcfImport import_mjcf(const std::string& xml, const std::string& source, const MjcfImportOptions& options = {});
MjcfImport load_mjcf_file(const std::string& path, const MjcfImportOptions& options = {});

}  // namespace whip
