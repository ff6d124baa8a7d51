// The converged task's L* (issue 34): the closest approach of the tip to the
// target in continuous time. Between two steps the configuration follows the
// cubic Hermite interpolant of (q, qd) at both ends,
//   q(s) = H00(s) q_k + H10(s) h qd_k + H01(s) q_k+1 + H11(s) h qd_k+1,  s = (t - t_k) / h,
//   H00 = 2s^3 - 3s^2 + 1, H10 = s^3 - 2s^2 + s, H01 = -2s^3 + 3s^2, H11 = s^3 - s^2,
// which is 4th-order accurate (as RK4's steps; the IMEX scheme's are 3rd); the tip is the exact forward
// kinematics of q(s). An interval whose lower bound on the distance lies below
// the best step distance so far is kept as a candidate (dropped once the best
// falls below its bound); when the run ends (finish()), the candidates are searched
// in the order of their bounds, while a bound lies below the best distance found:
// 8 samples, then a golden-section search around the best one. The bound: the tip's path over the interval is
// at most P = sum_j reach_j max_s |dq_j/ds| <= sum_j reach_j (1.5 |dq_j| + h |qd_k,j| + h |qd_k+1,j|)
// (|6 s (1 - s)| <= 1.5, |1 - 4s + 3s^2| <= 1, |3s^2 - 2s| <= 1 on [0, 1]), so the
// distance is at least (d_k + d_k+1 - P) / 2 everywhere on it (triangle inequality
// from both ends). Hinge trees only (nq == nv).
#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/model.hpp"
#include "integrators/run_loop.hpp"

namespace whip {

class ClosestApproach final : public RunObserver {
 public:
  // `reach`: the tip's reach per joint (point_reach); h the fixed step.
  ClosestApproach(const Model& model, const Vec3& target, double h, const Eigen::VectorXd& reach);
  void observe(long k, const Integrator& state) override;
  // Searches the candidate intervals; call once the run is over, before reading L, t, tip.
  void finish();

  double L = 0.0, t = 0.0;  // the closest approach and its time
  Vec3 tip = Vec3::Zero();  // the tip there
  long searched = 0;        // intervals searched

 private:
  struct Interval {
    long k = 0;  // [t_k-1, t_k]
    double bound = 0.0, d0 = 0.0, d1 = 0.0;
    Eigen::VectorXd q0, v0, q1, v1;
  };
  double distance_at(const Interval& c, double s);  // s in [0, 1]
  void search(const Interval& c);
  void consider(double d, double time, const Vec3& p);
  void keep(long k, double bound);  // the current interval as a candidate

  const Model& model_;
  Vec3 target_;
  double h_;
  const Eigen::VectorXd& reach_;
  Eigen::VectorXd q0_, v0_, q1_, v1_, qs_;
  std::vector<Interval> candidates_;  // live ones first, `live_` of them; the rest are spare buffers
  std::size_t live_ = 0;
  double d0_ = 0.0, d1_ = 0.0;
  Vec3 tip_s_ = Vec3::Zero();
};

}  // namespace whip
