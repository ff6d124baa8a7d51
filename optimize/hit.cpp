#include "optimize/hit.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/checked_number.hpp"
#include "core/error.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

void validate(const HitCriterion& c) {
  if (c.nodes < 1) throw InputError(fmt::format("hit nodes {}: expected at least 1 whip node", c.nodes));
  check_non_negative(c.radius, "hit radius");
}

NodeDistanceMinimum::NodeDistanceMinimum(const Model& model, const Vec3& target, double h, const HitCriterion& c)
    : model_(model), target_(target), h_(h), radius_(c.radius), data_(model) {
  validate(c);
  const std::vector<int>& nodes = model.summary.node_bodies;
  if (nodes.empty()) throw InputError("the hit criterion needs a whip: the model has no whip nodes");
  first_node_ = std::max(0, static_cast<int>(nodes.size()) - c.nodes);  // a shorter whip: all its nodes
  bodies_.assign(nodes.begin() + first_node_, nodes.end());
  prefix_ = *std::max_element(bodies_.begin(), bodies_.end()) + 1;  // parents precede children
}

void NodeDistanceMinimum::observe(long k, const Integrator& state) {
  forward_kinematics_prefix(model_, data_, state.q(), prefix_);
  for (std::size_t n = 0; n < bodies_.size(); ++n) {
    const int b = bodies_[n];
    const double d = (body_point(data_, b, model_.inertia[b].com) - target_).norm();
    if ((k == 0 && n == 0) || d < distance) {
      distance = d;
      t_min = static_cast<double>(k) * h_;
      node = first_node_ + static_cast<int>(n) + 1;
    }
  }
}

}  // namespace whip
