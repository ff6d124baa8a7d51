// The authors' hit criterion as an observer of the whip task (their
// repository's modules/objectives.py, DistFromTip2Target with tol = 15; the
// numbers in optimize/authors_data.hpp): at every step, the smallest distance
// from the target to the mass centres of the last `nodes` whip nodes; the run
// hits when its minimum over the steps is at most `radius` (the target sphere's
// radius plus the node sphere's). Their objective is that distance, or 0 on a hit.
#pragma once
#include <vector>

#include "core/data.hpp"
#include "core/model.hpp"
#include "integrators/run_loop.hpp"
#include "optimize/authors_data.hpp"

namespace whip {

class NodeDistanceMinimum final : public RunObserver {
 public:
  // InputError when the criterion's node count is < 1 or its radius not >= 0.
  NodeDistanceMinimum(const Model& model, const Vec3& target, double h, const HitCriterion& criterion);
  void observe(long k, const Integrator& state) override;

  double distance = 0.0;  // min over steps and the last nodes of |node - target| [m]
  double t_min = 0.0;     // its time (the state after step k has time k h)
  int node = 0;           // the node (1-based, 1 = next to the handle) at the minimum
  bool hit() const { return distance <= radius_; }

 private:
  const Model& model_;
  Vec3 target_;
  double h_, radius_;
  Data data_;
  std::vector<int> bodies_;  // the last nodes' bodies
  int first_node_ = 0;       // 0-based index of bodies_[0] among the nodes
  int prefix_ = 0;           // bodies that forward kinematics must cover
};

// Throws InputError naming the value: nodes >= 1, radius finite and >= 0.
void validate(const HitCriterion& criterion);

}  // namespace whip
