// Least-squares fit of eq. 6.1, c(t) = C e^(-t/tau) sin(2 pi f t + phi), to a
// sampled signal by Nelder-Mead (NLopt LN_NELDERMEAD, as MATLAB's fminsearch in
// the thesis, section 6.1), all four of C, tau, f and phi free.
#pragma once
#include <string>

#include <Eigen/Core>

namespace whip {

// Eq. 6.1 with the decay rate sigma = 1/tau (sigma = 0: undamped).
struct DampedSine {
  double amplitude = 0.0;     // C
  double decay_rate = 0.0;    // sigma = 1 / tau [1/s], >= 0
  double frequency_hz = 0.0;  // f
  double phase = 0.0;         // phi [rad]
  double operator()(double t) const;
  double decay_time() const;  // tau = 1 / sigma; +inf when sigma = 0
};

struct DampedSineFit {
  DampedSine start;
  DampedSine fit;            // C >= 0, phi in (-pi, pi]
  double rms_residual = 0.0;  // sqrt(mean (x - c(t))^2)
  int evaluations = 0;
  bool converged = false;    // Nelder-Mead stopped on its tolerances, not its evaluation limit
  std::string message;       // why not converged
};

struct DampedSineFitOptions {
  double xtol_rel = 1e-10;
  int max_evaluations = 20000;  // per Nelder-Mead run (two runs: the second restarts at the first's end)
};

// A start at frequency f (the FFT peak): sigma from the RMS of the first and
// last quarters of the record, ln(rms_1 / rms_4) / (3T/4), clamped at 0; then C
// and phi by linear least squares of x on e^(-sigma t) (sin, cos)(2 pi f t).
DampedSine damped_sine_start(const Eigen::VectorXd& t, const Eigen::VectorXd& x, double frequency_hz);

// Minimises sum (x_j - c(t_j))^2 over (C, sigma, f, phi), sigma >= 0, f >= 0.
// Throws InputError on mismatched sizes, fewer than 8 samples or non-finite data.
DampedSineFit fit_damped_sine(const Eigen::VectorXd& t, const Eigen::VectorXd& x, const DampedSine& start,
                              const DampedSineFitOptions& options = {});

}  // namespace whip
