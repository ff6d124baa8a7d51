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
  int add_hinge(const HingeSpec& spec);  // returns the new body index
  void set_tip(int body, const Vec3& offset);
  void set_gravity(const Vec3& g) { model_.gravity = g; }
  ModelSummary& summary() { return model_.summary; }
  int size() const { return model_.nv; }
  // Validates and returns the finished, immutable model.
  Model build() const;

 private:
  Model model_;
};

}  // namespace whip
