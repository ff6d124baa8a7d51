// Assembles a Model hinge by hinge and validates it.
#pragma once
#include <string>

#include "core/error.hpp"
#include "core/model.hpp"

namespace whip {

struct HingeSpec {
  int parent = -1;                 // -1: the world
  Vec3 origin = Vec3::Zero();      // joint origin in the parent body frame
  Vec3 axis = Vec3(0, -1, 0);      // unit axis
  Inertia body;                    // the child body's inertia
  double stiffness = 0.0;
  double damping = 0.0;
  double pivot_scale = 1.0;        // m l^2 of what the hinge swings (singularity scale)
  std::string name;
};

// A direction node (core/direction_node.hpp): two bodies at `origin`, the
// first massless, the second carrying `body`; spring k on the angle between
// the link and the parent's link, damper b on the perpendicular rates.
struct DirectionNodeSpec {
  int parent = -1;
  Vec3 origin = Vec3::Zero();
  Inertia body;
  double stiffness = 0.0;
  double damping = 0.0;
  double pivot_scale = 1.0;
  std::string name;  // the node; its parts are "<name> x" and "<name> y"
};

// A ball joint (core/ball_joint.hpp): three bodies at `origin`, the first two
// massless, the third carrying `body`; no spring, an isotropic damper b on the rates.
struct BallJointSpec {
  int parent = -1;
  Vec3 origin = Vec3::Zero();
  Inertia body;
  double damping = 0.0;
  double pivot_scale = 1.0;
  std::string name;  // the joint; its parts are "<name> x", "<name> y" and "<name> z"
};

class ModelBuilder {
 public:
  ModelBuilder() = default;
  // Starts from a built model's tree: change it, then build() derives everything again.
  explicit ModelBuilder(const Model& model) : fields_(model.fields()) {}
  int add_hinge(const HingeSpec& spec);  // returns the new body index
  int add_direction_node(const DirectionNodeSpec& spec);  // returns the second (mass) body
  int add_ball_joint(const BallJointSpec& spec);           // returns the third (mass) body
  void set_axis(int joint, const Vec3& axis);  // a unit axis for an existing hinge
  void set_tip(int body, const Vec3& offset);
  ModelSummary& summary() { return fields_.summary; }
  int size() const { return fields_.nv; }
  // Validates and returns the finished, immutable model (its derived constants computed).
  Model build() const;

 private:
  ModelFields fields_;
};

}  // namespace whip
