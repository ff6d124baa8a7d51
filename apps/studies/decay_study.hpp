// Figure 6-5 (`whip decay-fit`): the released whip's tip x(t) fitted by eq.
// 6.1 (apps/studies/decay_experiment.hpp), from a release angle or the tip's
// initial offset, against its lowest linear mode.
#pragma once
#include <optional>

#include "apps/studies/decay_experiment.hpp"

namespace whip::studies {

struct DecayStudyOptions {
  ModelConfig model;                    // a planar whip on a fixed pivot (the fitted whip: preset("fitted"))
  IntegratorOptions integrator;
  DecayExperimentOptions experiment;    // its angle is set from angle or tip_offset
  std::optional<double> angle;          // release angle [rad], or
  std::optional<double> tip_offset;     // the straight whip's tip this far out in x [m] (default below)
  static constexpr double default_tip_offset = 0.2;
};

struct DecayStudyResult {
  DecayExperimentResult result;
  double angle = 0.0;          // the release angle used
  double tip_offset = 0.0;     // length * sin(angle)
  double whip_length = 0.0;
  double duration = 0.0, sample_rate = 0.0;
};

// Throws InputError (bad options, both angle and tip offset) and NumericalError
// (a diverged run, no FFT peak, no underdamped mode). A fit that did not
// converge is reported in result.fit.converged, not thrown.
DecayStudyResult run_decay_study(const DecayStudyOptions& options);

}  // namespace whip::studies
