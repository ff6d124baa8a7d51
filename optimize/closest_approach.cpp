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
    return;
  }
  consider(d1_, time, p);
  double path = 0.0;  // the bound P of the header
  for (Eigen::Index j = 0; j < q1_.size(); ++j)
    path += reach_[j] * (1.5 * std::abs(q1_[j] - q0_[j]) + h_ * (std::abs(v0_[j]) + std::abs(v1_[j])));
  if (0.5 * (d0_ + d1_ - path) < L) search(k);
}

double ClosestApproach::distance_at(double s) {
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  qs_ = h00 * q0_ + (h10 * h_) * v0_ + h01 * q1_ + (h11 * h_) * v1_;
  tip_s_ = point_position(model_, qs_, model_.tip_body, model_.tip_offset);
  return (tip_s_ - target_).norm();
}

void ClosestApproach::search(long k) {
  ++searched;
  const double t_start = static_cast<double>(k - 1) * h_;
  constexpr int samples = 8;
  double s_best = 0.0, d_best = d0_;
  for (int i = 1; i < samples; ++i) {
    const double s = static_cast<double>(i) / samples, d = distance_at(s);
    consider(d, t_start + s * h_, tip_s_);
    if (d < d_best) {
      d_best = d;
      s_best = s;
    }
  }
  if (d1_ < d_best) s_best = 1.0;
  // Golden section on the samples' bracket around the best one.
  double a = std::max(0.0, s_best - 1.0 / samples), b = std::min(1.0, s_best + 1.0 / samples);
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = distance_at(x1);
  consider(f1, t_start + x1 * h_, tip_s_);
  double f2 = distance_at(x2);
  consider(f2, t_start + x2 * h_, tip_s_);
  for (int i = 0; i < 30; ++i) {  // the bracket shrinks to 0.25 x 0.618^30 = 1e-7 of the step
    if (f1 < f2) {
      b = x2;
      x2 = x1;
      f2 = f1;
      x1 = b - g * (b - a);
      f1 = distance_at(x1);
      consider(f1, t_start + x1 * h_, tip_s_);
    } else {
      a = x1;
      x1 = x2;
      f1 = f2;
      x2 = a + g * (b - a);
      f2 = distance_at(x2);
      consider(f2, t_start + x2 * h_, tip_s_);
    }
  }
}

}  // namespace whip
