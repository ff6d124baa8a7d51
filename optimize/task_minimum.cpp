#include "optimize/task_minimum.hpp"

#include <algorithm>

#include "dynamics/kinematics.hpp"

namespace whip {

TaskMinimum::TaskMinimum(const Model& model, const Vec3& target, double h, const Eigen::VectorXd& reach,
                         ImpedanceController& controller, const TaskSampleFn& sample, int sample_every)
    : model_(model),
      target_(target),
      h_(h),
      reach_(reach),
      controller_(controller),
      sample_(sample),
      sample_every_(sample_every),
      can_skip_(model.nq == model.nv),
      tau_(Eigen::VectorXd::Zero(model.nv)) {}

void TaskMinimum::observe(long k, const Integrator& state) {
  const Eigen::VectorXd& q = state.q();
  if (k == 0) {
    q_exact_ = q;
    for (auto& v : ring_) v = q;
    for (auto& v : around_) v = q;
  }
  consider(k, q);
  remember(k, q);
  record(k, state);
}

void TaskMinimum::consider(long k, const Eigen::VectorXd& q) {
  if (k > 0 && can_skip_) {
    const double moved = reach_.dot((q - q_exact_).cwiseAbs());
    if (distance_exact_ - moved > L_star * (1.0 + 1e-12) + 1e-12) return;
  }
  const Vec3 tip = point_position(model_, q, model_.tip_body, model_.tip_offset);
  const double d = (tip - target_).norm();
  q_exact_ = q;
  distance_exact_ = d;
  if (k == 0 || d < L_star) {
    L_star = d;
    t_star = static_cast<double>(k) * h_;
    tip_at_min = tip;
    k_min_ = k;
  }
}

void TaskMinimum::remember(long k, const Eigen::VectorXd& q) {
  ring_[static_cast<std::size_t>(k % 3)] = q;
  if (k == k_min_) {
    for (long j = 0; j < 3; ++j)
      around_[static_cast<std::size_t>(j)] = ring_[static_cast<std::size_t>(std::max(0L, k - 2 + j) % 3)];
    captured_after_ = 0;
  } else if (k > k_min_ && captured_after_ < 2) {
    around_[static_cast<std::size_t>(3 + captured_after_)] = q;
    ++captured_after_;
  }
}

void TaskMinimum::record(long k, const Integrator& state) {
  if (!sample_ || k % sample_every_ != 0) return;
  const double t = static_cast<double>(k) * h_;
  controller_(t, state.q(), state.qd(), tau_);
  sample_(TaskSample{t, state.q(), state.qd(), controller_.phi(), tau_});
}

void TaskMinimum::continuous_minimum(double& L, double& t) const {
  // around_[j] is the state of step k_min - 2 + j: valid for a step >= 0 and,
  // after the minimum, once captured. Between two steps the tip follows the
  // Lagrange cubic through the four steps around the interval.
  auto valid = [&](int j) { return k_min_ - 2 + j >= 0 && (j <= 2 || j - 2 <= captured_after_); };
  std::array<Vec3, 5> tip;
  for (int j = 0; j < 5; ++j)
    if (valid(j))
      tip[static_cast<std::size_t>(j)] =
          point_position(model_, around_[static_cast<std::size_t>(j)], model_.tip_body, model_.tip_offset);
  L = L_star;
  t = t_star;
  constexpr int samples = 256;
  for (int a : {0, 1}) {  // points a..a+3; the interval [k_min - 1 + a, k_min + a]
    if (!valid(a) || !valid(a + 3)) continue;
    const Vec3 &p0 = tip[static_cast<std::size_t>(a)], &p1 = tip[static_cast<std::size_t>(a + 1)],
               &p2 = tip[static_cast<std::size_t>(a + 2)], &p3 = tip[static_cast<std::size_t>(a + 3)];
    for (int i = 1; i < samples; ++i) {
      const double x = static_cast<double>(i) / samples;  // nodes at -1, 0, 1, 2
      const double l0 = -x * (x - 1) * (x - 2) / 6, l1 = (x + 1) * (x - 1) * (x - 2) / 2,
                   l2 = -(x + 1) * x * (x - 2) / 2, l3 = (x + 1) * x * (x - 1) / 6;
      const double d = (l0 * p0 + l1 * p1 + l2 * p2 + l3 * p3 - target_).norm();
      if (d < L) {
        L = d;
        t = (static_cast<double>(k_min_ - 1 + a) + x) * h_;
      }
    }
  }
}

}  // namespace whip
