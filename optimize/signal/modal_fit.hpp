// Identification of a uniform whip's joint stiffness k and damping b from its
// lowest mode (thesis ch. 6, table 6.1): given the measured frequency F and
// decay time tau of the lowest mode, N nodes, total length L and mass M
// (m = M/N, l = L/N), find k, b > 0 with f_1(k, b) = F and tau_1(k, b) = tau.
#pragma once
#include <string>

#include "core/builders.hpp"
#include "core/constants.hpp"

namespace whip {

struct ModalFitTarget {
  double frequency_hz = 0.0;
  double decay_time_s = 0.0;
  int nodes = 0;
  double total_length = 0.0;
  double total_mass = 0.0;
  double gravity = standard_gravity;
  void validate() const;  // throws InputError naming the bad value
};

struct ModalFitResult {
  bool feasible = false;   // a positive (k, b) can exist: F above the k = 0 frequency
  bool converged = false;  // both relative residuals below 1e-9, k, b > 0
  double stiffness = 0.0, damping = 0.0;         // the fit (k, b)
  double frequency_hz = 0.0, decay_time_s = 0.0;  // the fitted model's lowest mode
  double start_stiffness = 0.0, start_damping = 0.0;
  double zero_stiffness_frequency_hz = 0.0;  // lowest undamped frequency at k = 0 (the lower bound on F)
  int evaluations = 0;
  std::string message;  // why not feasible / not converged
};

// The fundamental mode of the fixed-pivot chain (analytic matrices): the
// least-damped underdamped mode (longest decay time), which is the lowest in
// frequency among the lightly damped ones; heavily damped complex pairs from
// coalescing overdamped eigenvalues (damping ratio ~ 1) are passed over.
// Returns false when there is no underdamped mode.
bool lowest_mode(const WhipSpec& whip, double gravity, double& frequency_hz, double& decay_time_s);

// Lowest undamped frequency [Hz] of the uniform chain (b = 0).
double lowest_undamped_frequency(int nodes, double length, double mass, double stiffness, double gravity = standard_gravity);

// Levenberg-Marquardt (Eigen unsupported) on (log k, log b), so k, b > 0, with
// residuals (f_1/F - 1, tau_1/tau - 1). Start: k0 solves the undamped
// frequency equation omega_1(k0)^2 = (2 pi F)^2 + 1/tau^2 (|lambda|^2 of a
// damped mode) by bisection; b0 = 2 (phi^T M phi) / (tau phi^T phi) from the
// first-order decay rate Re(lambda) = -b phi^T phi / (2 phi^T M phi) of the
// undamped mode phi (B = b I in relative angles); then k0 is corrected at fixed
// b0 by bisection on the damped frequency f_1(k, b0) = F (the damping shifts f,
// and f depends only weakly on k where gravity dominates).
ModalFitResult fit_lowest_mode(const ModalFitTarget& target);

}  // namespace whip
