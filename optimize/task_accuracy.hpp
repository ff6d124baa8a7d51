// The task's accuracy (issue 34): `thesis` is the thesis's definition (the
// authors' setting: semi-implicit Euler at h = 1e-4, L* the minimum over the
// steps); `converged` makes L* a property of the movement, not of the step:
// the closest approach in continuous time (optimize/closest_approach.hpp) on
// RK4 at the step converged_step() chooses for the model, measured to agree
// with CVODE (rtol 1e-10, atol 1e-12) within 0.05 mm on every entry of
// data/movements/best_known.json (docs/results.md, "The converged task").
#pragma once
#include <string>

#include "core/model.hpp"
#include "integrators/integrator.hpp"

namespace whip {

enum class TaskAccuracy { thesis, converged };

// "thesis" | "converged"; InputError otherwise.
TaskAccuracy parse_task_accuracy(const std::string& name);
const char* to_string(TaskAccuracy accuracy);

// RK4's largest step by accuracy, measured (docs/results.md): at 5e-4 s the
// closest approach of every non-stiff best-known entry is within 0.007 mm of CVODE's.
constexpr double converged_accuracy_step = 5e-4;
// The fraction of RK4's stability limit the step keeps (the limit is computed
// at the rest posture; the damping modes shift a little as the whip bends).
constexpr double converged_stability_margin = 0.85;
// RK4's real-axis stability interval: |h lambda| <= 2.785 for a real, negative lambda.
constexpr double rk4_real_stability = 2.785;

// The largest eigenvalue [1/s] of M(q)^-1 B at q (M the joint-space mass matrix,
// B = diag(b_i) the joint dampers): the fastest damped mode, which bounds an
// explicit step by h lambda <= rk4_real_stability. For the fitted whip with the
// planar arm it is 23,479 1/s at rest, 15.9 times b / (m l^2) = 1,479 1/s.
double damping_rate_max(const Model& model, const Eigen::VectorXd& q);
// The converged task's RK4 step for `model`: the largest of 5e-4, 2.5e-4,
// 2e-4, 1e-4, 5e-5, 2.5e-5, 1e-5 s (each divides t0 = 0.1 s and T = 3 s) that is
// at most converged_accuracy_step and converged_stability_margin x
// rk4_real_stability / damping_rate_max at the rest posture.
double converged_step(const Model& model);
// `base` (its divergence policy kept) as the converged task's integrator: RK4 at converged_step(model).
IntegratorOptions converged_integrator(const Model& model, IntegratorOptions base);

}  // namespace whip
