// The task's accuracy (issue 34): `thesis` is the thesis's definition (the
// authors' setting: semi-implicit Euler at h = 1e-4, L* the minimum over the
// steps); `converged` makes L* a property of the movement, not of the step:
// the closest approach in continuous time (optimize/closest_approach.hpp) on
// the scheme and step converged_integrator() chooses for the model (RK4, or
// the IMEX scheme with implicit dampers at 5e-4 s), measured to agree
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

// The converged task's step by accuracy, measured (docs/results.md): at 5e-4 s
// the closest approach of every best-known entry is within 0.013 mm of CVODE's.
constexpr double converged_accuracy_step = 5e-4;
// The fraction of a scheme's stability limit the step keeps (the limits are
// computed at the rest posture; the modes shift a little as the whip bends).
constexpr double converged_stability_margin = 0.85;
// Stability intervals: RK4 on the negative real axis |h lambda| <= 2.785 and on
// the imaginary axis |h omega| <= 2 sqrt 2; a 3-stage, 3rd-order explicit RK (the
// explicit part of ARS(2,3,3)) on the imaginary axis |h omega| <= sqrt 3.
constexpr double rk4_real_stability = 2.785;
constexpr double rk4_imaginary_stability = 2.8284271247461903;
constexpr double rk3_imaginary_stability = 1.7320508075688772;

// The largest eigenvalue [1/s] of M(q)^-1 B at q (M the joint-space mass matrix,
// B = diag(b_i) the joint dampers): the fastest damped mode, which bounds an
// explicit step by h lambda <= rk4_real_stability. For the fitted whip with the
// planar arm it is 23,479 1/s at rest, 15.9 times b / (m l^2) = 1,479 1/s.
double damping_rate_max(const Model& model, const Eigen::VectorXd& q);
// The fastest spring mode [rad/s] at q: sqrt of the largest eigenvalue of M(q)^-1 K.
double spring_frequency_max(const Model& model, const Eigen::VectorXd& q);

// The converged task's scheme and step for `model`, from the rest posture's
// modes: the largest step of 5e-4, 2.5e-4, 2e-4, 1e-4, 5e-5, 2.5e-5, 1e-5 s (each
// divides t0 = 0.1 s and T = 3 s) at which RK4 is stable for the dampers and the
// springs (within the margin): RK4 there; where the dampers bound RK4's step
// below 5e-4 s (the fitted whip: 1.19e-4 s), the IMEX scheme that treats them
// implicitly (integrators/imex.hpp) at the largest step its explicit part allows.
// `base`'s divergence policy is kept.
IntegratorOptions converged_integrator(const Model& model, IntegratorOptions base);

}  // namespace whip
