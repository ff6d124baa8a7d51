// MJCF (MuJoCo's XML) export of any Model, so that the same whip loads in
// MuJoCo. Hinges at one point with massless bodies between them (a spatial
// node, the spatial shoulder) become one MJCF body with several joints, which
// MuJoCo composes in order, exactly as the massless chain does. A ball joint's
// three bodies become one MJCF body with one joint of type ball.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/model.hpp"

namespace whip {

// MuJoCo's compiler rejects inertias below mjMINVAL = 1e-15; a zero principal
// inertia (an ideal point mass) is written as this placeholder.
constexpr double mjcf_inertia_placeholder = 1e-12;

struct MjcfOptions {
  double timestep = 1e-4;       // <option timestep>, integrator="Euler"
  std::optional<Vec3> target;   // a world site "target" when given
  bool visual_geoms = true;     // capsules and spheres (contype = conaffinity = 0)
  bool energy = true;           // <flag energy="enable">
  std::string name = "whip";
  std::string description;      // written as an XML comment
  void validate() const;
};

// One MJCF body: our bodies joints.front() .. joints.back() merged, carrying
// the inertia of joints.back() (every other member is massless).
struct MjcfBody {
  std::string name;
  int parent = -1;          // index into the MjcfBody list, -1 the world
  std::vector<int> joints;  // our joint (= body) indices, in order
  int body() const { return joints.back(); }
};

std::vector<MjcfBody> mjcf_bodies(const Model& model);
// The joint's MJCF name: its name with every character but [A-Za-z0-9_] as '_'.
// A ball joint's three parts ("<name> x", "… y", "… z") share one MJCF ball joint, "<name>".
std::string mjcf_joint_name(const Model& model, int joint);

// True when every joint has an MJCF form (core/joint_configuration.hpp: a direction node has none).
bool mjcf_exportable(const Model& model);
// Whether principal inertia k of `body` is written as the placeholder.
bool mjcf_inertia_is_placeholder(const Model& model, int body, int k);

// The whole document. A non-diagonal inertia is written as fullinertia (MuJoCo
// diagonalises it). Throws InputError for a massless body that cannot be merged.
std::string write_mjcf(const Model& model, const MjcfOptions& options = {});

}  // namespace whip
