// Section 5.2.2, figure 5-2 (`whip spectrum`): the spectral analysis of the
// pivot-excited chain (apps/studies/spectrum_experiment.hpp) for one model at
// several joint dampings b, as figures 5-1 and 5-2 compare b = 0, 0.0005, 0.001.
#pragma once
#include <vector>

#include "apps/studies/spectrum_experiment.hpp"

namespace whip::studies {

struct DampingRun {
  double damping = 0.0;  // node 1's b (every node's, for a uniform whip)
  ModelConfig config;
};

// Each b of `dampings` set on every node; without dampings, the model itself,
// or, when `figure_columns`, the model with its dampings scaled by 0, 1/2 and 1
// ({0, 0.0005, 0.001} for b = 0.001, the figures' columns). Throws InputError
// on a damping that is not a finite number >= 0.
std::vector<DampingRun> damping_runs(const ModelConfig& base, const std::vector<double>& dampings,
                                     bool figure_columns);

struct SpectrumStudyOptions {
  std::vector<DampingRun> runs;   // the models (damping_runs())
  IntegratorOptions integrator;   // a fixed step must divide the sample period
  SpectrumExperimentOptions experiment;
};

struct SpectrumRun {
  double damping = 0.0;
  SpectrumExperimentResult result;
};

// Throws InputError (bad options, not a planar chain on a fixed pivot) and
// NumericalError naming b when a run diverges or has no peak.
std::vector<SpectrumRun> run_spectrum_study(const SpectrumStudyOptions& options);

}  // namespace whip::studies
