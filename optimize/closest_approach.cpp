#include "optimize/closest_approach.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

ClosestApproach::ClosestApproach(const Model& model, const Vec3& target, double h, const Eigen::VectorXd& reach)
    : model_(model), target_(target), h_(h), reach_(reach) {
  if (model.nq != model.nv)
    throw InputError("the closest approach in continuous time needs a hinge model: expected no direction nodes");
  q0_ = v0_ = q1_ = v1_ = qs_ = Eigen::VectorXd::Zero(model.nv);
}

void ClosestApproach::consider(double d, double time, const Vec3& p) {
  if (d < L) {
    L = d;
    t = time;
    tip = p;
  }
}

void ClosestApproach::observe(long k, const Integrator& state) {
  q0_.swap(q1_);
  v0_.swap(v1_);
  d0_ = d1_;
  q1_ = state.q();
  v1_ = state.qd();
  const Vec3 p = point_position(model_, q1_, model_.tip_body, model_.tip_offset);
  d1_ = (p - target_).norm();
  const double time = static_cast<double>(k) * h_;
  if (k == 0) {
    L = d1_;
    t = time;
    tip = p;
    live_ = 0;
    searched = 0;
    return;
  }
  if (d1_ < L) {
    consider(d1_, time, p);
    std::size_t j = 0;  // drop the candidates the new best rules out
    for (std::size_t i = 0; i < live_; ++i)
      if (candidates_[i].bound < L) std::swap(candidates_[j++], candidates_[i]);
    live_ = j;
  }
  double path = 0.0;  // the bound P of the header
  for (Eigen::Index j = 0; j < q1_.size(); ++j)
    path += reach_[j] * (1.5 * std::abs(q1_[j] - q0_[j]) + h_ * (std::abs(v0_[j]) + std::abs(v1_[j])));
  const double bound = 0.5 * (d0_ + d1_ - path);
  if (bound < L) keep(k, bound);
}

void ClosestApproach::keep(long k, double bound) {
  if (live_ == candidates_.size()) candidates_.emplace_back();
  Interval& c = candidates_[live_++];
  c.k = k;
  c.bound = bound;
  c.d0 = d0_;
  c.d1 = d1_;
  c.q0 = q0_;
  c.v0 = v0_;
  c.q1 = q1_;
  c.v1 = v1_;
}

void ClosestApproach::finish() {
  std::sort(candidates_.begin(), candidates_.begin() + static_cast<std::ptrdiff_t>(live_),
            [](const Interval& a, const Interval& b) { return a.bound < b.bound; });
  for (std::size_t i = 0; i < live_ && candidates_[i].bound < L; ++i) search(candidates_[i]);
  live_ = 0;
}

double ClosestApproach::distance_at(const Interval& c, double s) {
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  qs_ = h00 * c.q0 + (h10 * h_) * c.v0 + h01 * c.q1 + (h11 * h_) * c.v1;
  tip_s_ = point_position(model_, qs_, model_.tip_body, model_.tip_offset);
  return (tip_s_ - target_).norm();
}

void ClosestApproach::search(const Interval& c) {
  ++searched;
  const double t_start = static_cast<double>(c.k - 1) * h_;
  constexpr int samples = 8;
  double s_best = 0.0, d_best = c.d0;
  for (int i = 1; i < samples; ++i) {
    const double s = static_cast<double>(i) / samples, d = distance_at(c, s);
    consider(d, t_start + s * h_, tip_s_);
    if (d < d_best) {
      d_best = d;
      s_best = s;
    }
  }
  if (c.d1 < d_best) s_best = 1.0;
  // Golden section on the samples' bracket around the best one.
  double a = std::max(0.0, s_best - 1.0 / samples), b = std::min(1.0, s_best + 1.0 / samples);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = distance_at(c, x1);
  consider(f1, t_start + x1 * h_, tip_s_);
  double f2 = distance_at(c, x2);
  consider(f2, t_start + x2 * h_, tip_s_);
  for (int i = 0; i < 30; ++i) {  // the bracket shrinks to 0.25 x 0.618^30 = 1e-7 of the step
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = distance_at(c, x1);
      consider(f1, t_start + x1 * h_, tip_s_);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = distance_at(c, x2);
      consider(f2, t_start + x2 * h_, tip_s_);
    }
  }
}

}  // namespace whip
