#include "apps/studies/decay_experiment.hpp"

#include <cmath>

#include <fmt/format.h>

#include "apps/studies/chain_record.hpp"
#include "core/checked_number.hpp"
#include "optimize/signal/spectrum.hpp"
#include "core/error.hpp"
#include "dynamics/linearization.hpp"
#include "optimize/signal/modal_fit.hpp"

namespace whip {

void DecayExperimentOptions::validate() const {
  if (!std::isfinite(angle) || angle == 0.0 || std::abs(angle) >= 1.5707963267948966)
    throw InputError(fmt::format("release angle {} rad: expected a finite nonzero angle below pi/2 in size", angle));
  check_positive(duration, "duration");
  check_positive(sample_rate, "sample rate");
  const double samples = std::floor(duration * sample_rate + 1e-9) + 1.0;
  if (samples < 16 || samples > max_record_samples)
    throw InputError(fmt::format("{} s at {} Hz is {} samples: expected 16 to {:g}", duration, sample_rate, samples,
                                 max_record_samples));
  if (padded_length < samples || padded_length > (1 << 26))
    throw InputError(fmt::format("padded length {}: expected at least the record's {} samples and at most 2^26",
                                 padded_length, samples));
}

double release_angle_for_tip_offset(double offset, double whip_length) {
  if (!std::isfinite(offset) || offset == 0.0 || !(std::abs(offset) < whip_length))
    throw InputError(fmt::format("tip offset {} m: expected nonzero and shorter than the whip's {:.6g} m", offset,
                                 whip_length));
  return std::asin(offset / whip_length);
}

DecayExperimentResult run_decay_experiment(const ModelConfig& config, const IntegratorOptions& integrator,
                                           const DecayExperimentOptions& o) {
  o.validate();
  require_fixed_pivot_chain(config, "the decay experiment");
  const Model model = config.build();
  DecayExperimentResult r;
  try {
    if (!lowest_mode(config.whip, -model.gravity.z(), r.linear_frequency_hz, r.linear_decay_time_s))
      throw AnalysisError("the linearised whip has no underdamped mode to compare with");
  } catch (const LinearizationError& e) {
    throw AnalysisError(e.what());
  }

  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nv);
  q0[0] = o.angle;  // the straight chain rotated about the pivot (relative angles: only the first)
  const SimulationResult sim = simulate_record(model, Inputs{}, integrator, q0, o.duration, o.sample_rate);
  const Trajectory& tr = sim.trajectory;
  r.time = tr.samples.col(0).head(tr.rows);
  r.tip_x = tr.samples.col(tr.col_tip()).head(tr.rows);
  r.stats = sim.stats;
  r.wall_s = sim.wall_s;

  const Spectrum s = amplitude_spectrum(r.tip_x, o.sample_rate, Window::hann, o.padded_length);
  const auto peak = find_peak(s, 2.0 / o.duration, 0.5 * o.sample_rate);  // above the Hann main lobe of the mean
  if (!peak) throw AnalysisError("the tip's x(t) has no spectral peak to start the fit from");
  r.fft_peak_hz = peak->frequency_hz;
  // Eq. 6.1 has no offset: x is fitted about the pivot's x = 0, the rest position.
  r.fit = fit_damped_sine(r.time, r.tip_x, damped_sine_start(r.time, r.tip_x, r.fft_peak_hz));
  return r;
}

}  // namespace whip
