// Figure 6-5: the fitted whip released from the fixed pivot, straight and
// rotated so that its tip starts `tip_offset` out (asin(0.2 / 1.8) = 0.1113 rad
// for the 1.8 m whip), recorded for 20 s at 500 Hz; eq. 6.1 is fitted to the
// tip's x(t) by Nelder-Mead from the FFT peak and compared with the lowest
// linear mode (eq. 5.1).
#pragma once
#include <Eigen/Core>

#include "optimize/signal/damped_sine_fit.hpp"
#include "core/presets.hpp"
#include "integrators/simulation.hpp"

namespace whip {

struct DecayExperimentOptions {
  double angle = 0.0;          // release angle of the straight chain [rad], nonzero
  double duration = 20.0;      // s
  double sample_rate = 500.0;  // Hz
  int padded_length = 1 << 20; // FFT length for the starting frequency
  void validate() const;       // throws InputError naming the value
};

// The release angle that puts the straight chain's tip `offset` m out: asin(offset / length).
// Throws InputError unless 0 < |offset| < length.
double release_angle_for_tip_offset(double offset, double whip_length);

struct DecayExperimentResult {
  Eigen::VectorXd time, tip_x;  // the record (tip x in the world; the pivot is at x = 0)
  double fft_peak_hz = 0.0;     // refined FFT peak of x(t): the fit's starting frequency
  DampedSineFit fit;            // eq. 6.1
  double linear_frequency_hz = 0.0, linear_decay_time_s = 0.0;  // lowest (least-damped) linear mode
  IntegratorStats stats;
  double wall_s = 0.0;
};

// Throws InputError (bad options, not a planar fixed-pivot whip) or
// AnalysisError (diverged run, no FFT peak, no underdamped linear mode).
DecayExperimentResult run_decay_experiment(const ModelConfig& config, const IntegratorOptions& integrator,
                                           const DecayExperimentOptions& options);

}  // namespace whip
