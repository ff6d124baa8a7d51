// The spectral analysis of section 5.2.2 (figure 5-2): the fixed-pivot chain,
// at rest, is excited by the pivot motion of eq. 4.1; the N-th relative joint
// angle is recorded, and a segment of it is windowed, zero-padded and
// transformed. The refined peak is compared with the linear modes (eq. 5.1).
#pragma once
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "optimize/signal/damped_sine_fit.hpp"
#include "optimize/signal/spectrum.hpp"
#include "core/presets.hpp"
#include "integrators/simulation.hpp"

namespace whip {

struct SpectrumExperimentOptions {
  double amplitude = 0.02, start = 1.5, width = 0.1;  // eq. 4.1: (A, t0, w)
  double duration = 300.0;                            // the record [s]
  double sample_rate = 500.0;                         // Hz
  double segment_start = 20.0, segment_end = 60.0;    // the analysed segment [s], end excluded
  int padded_length = 1 << 20;                        // FFT length of the refined spectrum
  bool fit_damped_sine = false;                       // also fit eq. 6.1 to the segment
  // Throws InputError naming the value: the segment inside the record, at
  // least 16 samples in it, the padding not shorter than it (at most 2^26), ...
  void validate() const;
  int segment_samples() const;  // samples in [segment_start, segment_end)
};

// The spectrum's largest local maximum within 3 raw bins (3 / T) of one linear
// mode's frequency; a mode that has decayed leaves only leakage there, far
// below the dominant peak.
struct ModePeak {
  double theory_hz = 0.0;
  double decay_time_s = 0.0;  // the linear mode's; +inf undamped
  std::optional<SpectralPeak> peak;
};

struct SegmentAnalysis {
  Spectrum spectrum;                 // Hann, padded to padded_length
  Spectrum raw_spectrum;             // rectangular, unpadded (numpy.fft on the segment, as the thesis)
  std::optional<SpectralPeak> dominant;  // the largest peak above two raw bins (the Hann main-lobe half-width)
  std::optional<SpectralPeak> raw;       // the largest raw bin (its bin_frequency_hz)
  std::vector<ModePeak> mode_peaks;
  std::optional<DampedSineFit> fit;  // time measured from segment_start
};

// Analyses samples x taken at `sample_rate` (the segment only) against the
// linear modes' frequencies and decay times.
SegmentAnalysis analyse_segment(const Eigen::VectorXd& x, double sample_rate, int padded_length,
                                const std::vector<double>& theory_hz, const std::vector<double>& theory_decay_s,
                                bool with_fit);

struct SpectrumExperimentResult {
  Eigen::VectorXd time, angle;  // the whole record: t and q_N (the N-th relative joint angle)
  int segment_first = 0;        // index of the segment's first sample in the record
  SegmentAnalysis analysis;
  std::vector<double> theory_hz, theory_decay_s;  // the linear modes, ascending frequency
  IntegratorStats stats;
  double wall_s = 0.0;
};

// Throws InputError (bad options, not a planar fixed-pivot whip) or
// AnalysisError (the run diverged).
SpectrumExperimentResult run_spectrum_experiment(const ModelConfig& config, const IntegratorOptions& integrator,
                                                 const SpectrumExperimentOptions& options);

}  // namespace whip
