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

class ModelBuilder {
 public:
  ModelBuilder() = default;
  // Starts from a built model's tree: change it, then build() derives everything again.
  explicit ModelBuilder(const Model& model) : fields_(model.fields()) {}
  int add_hinge(const HingeSpec& spec);  // returns the new body index
  void set_axis(int joint, const Vec3& axis);  // a unit axis for an existing hinge
  void set_tip(int body, const Vec3& offset);
  void set_gravity(const Vec3& g) { fields_.gravity = g; }
  ModelSummary& summary() { return fields_.summary; }
  int size() const { return fields_.nv; }
  // Validates and returns the finished, immutable model (its derived constants computed).
  Model build() const;

 private:
  ModelFields fields_;
};

}  // namespace whip
