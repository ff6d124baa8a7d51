#include "apps/studies/spectrum_experiment.hpp"

#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "apps/studies/chain_record.hpp"
#include "core/checked_number.hpp"
#include "core/error.hpp"
#include "dynamics/linearization.hpp"

namespace whip {
namespace {

void require_finite(double v, const char* what) { check_finite(v, what); }

}  // namespace

int SpectrumExperimentOptions::segment_samples() const {
  return static_cast<int>(std::lround(segment_end * sample_rate) - std::lround(segment_start * sample_rate));
}

void SpectrumExperimentOptions::validate() const {
  require_finite(amplitude, "excitation amplitude");
  require_finite(start, "excitation start");
  check_positive(width, "excitation width");
  check_positive(duration, "duration");
  check_positive(sample_rate, "sample rate");
  if (duration * sample_rate > max_record_samples)
    throw InputError(fmt::format("{} s at {} Hz is {:g} samples: expected at most {:g}", duration, sample_rate,
                                 duration * sample_rate, max_record_samples));
  if (!(start >= 0.0 && start + width < duration))
    throw InputError(fmt::format("excitation start {} s + width {} s: expected a pulse from t >= 0 that ends before "
                                 "the duration {} s",
                                 start, width, duration));
  if (!(std::abs(amplitude) <= 1e3))
    throw InputError(fmt::format("excitation amplitude {} m: expected |A| <= 1000 m", amplitude));
  require_finite(segment_start, "segment start");
  require_finite(segment_end, "segment end");
  if (segment_start < 0.0) throw InputError(fmt::format("segment start {} s: expected >= 0", segment_start));
  if (!(segment_end > segment_start))
    throw InputError(fmt::format("segment end {} s: expected after the segment start {} s", segment_end, segment_start));
  if (segment_end > duration)
    throw InputError(fmt::format("segment end {} s: expected inside the record, at most its duration {} s", segment_end,
                                 duration));
  const int n = segment_samples();
  if (n < 16)
    throw InputError(fmt::format("segment {} s .. {} s at {} Hz holds {} samples: expected at least 16", segment_start,
                                 segment_end, sample_rate, n));
  if (padded_length < n || padded_length > (1 << 26))
    throw InputError(fmt::format("padded length {}: expected at least the segment's {} samples and at most 2^26",
                                 padded_length, n));
}

SegmentAnalysis analyse_segment(const Eigen::VectorXd& x, double sample_rate, int padded_length,
                                const std::vector<double>& theory_hz, const std::vector<double>& theory_decay_s,
                                bool with_fit) {
  SegmentAnalysis a;
  a.spectrum = amplitude_spectrum(x, sample_rate, Window::hann, padded_length);
  a.raw_spectrum = amplitude_spectrum(x, sample_rate, Window::rectangular);
  const double nyquist = 0.5 * sample_rate;
  const double lowest = 2.0 * a.raw_spectrum.bin_hz();  // Hann main-lobe half-width: the mean's leakage
  a.dominant = find_peak(a.spectrum, lowest, nyquist);
  a.raw = find_peak(a.raw_spectrum, lowest, nyquist);
  // A mode's line lies within its Hann main lobe (2 raw bins) of the theory; one more bin of margin.
  const double reach = 3.0 * a.raw_spectrum.bin_hz();
  for (std::size_t i = 0; i < theory_hz.size(); ++i) {
    const double f = theory_hz[i];
    a.mode_peaks.push_back(
        {f, theory_decay_s[i], find_peak(a.spectrum, std::max(f - reach, lowest), std::min(f + reach, nyquist))});
  }
  if (with_fit && a.dominant) {
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(x.size(), 0.0, (x.size() - 1) / sample_rate);
    const Eigen::VectorXd centred = x.array() - x.mean();
    a.fit = fit_damped_sine(t, centred, damped_sine_start(t, centred, a.dominant->frequency_hz));
  }
  return a;
}

SpectrumExperimentResult run_spectrum_experiment(const ModelConfig& config, const IntegratorOptions& integrator,
                                                 const SpectrumExperimentOptions& o) {
  o.validate();
  require_fixed_pivot_chain(config, "the spectrum experiment");
  const Model model = config.build();
  SpectrumExperimentResult r;
  try {
    const ModalAnalysis modal = modal_analysis(linearize_analytic(config.whip, -model.gravity.z()));
    for (const Mode& m : modal.modes) {
      r.theory_hz.push_back(m.frequency_hz);
      r.theory_decay_s.push_back(m.decay_time_s);
    }
  } catch (const LinearizationError& e) {
    throw AnalysisError(e.what());
  }

  Inputs inputs;
  inputs.base = std::make_shared<PivotExcitation>(o.amplitude, o.start, o.width);  // eq. 4.1, along x
  const SimulationResult sim =
      simulate_record(model, std::move(inputs), integrator, Eigen::VectorXd::Zero(model.nv), o.duration, o.sample_rate);
  const Trajectory& tr = sim.trajectory;
  r.time = tr.samples.col(0).head(tr.rows);
  r.angle = tr.samples.col(tr.col_q(model.nv - 1)).head(tr.rows);
  r.stats = sim.stats;
  r.wall_s = sim.wall_s;

  r.segment_first = static_cast<int>(std::lround(o.segment_start * o.sample_rate));
  const int n = o.segment_samples();
  if (r.segment_first + n > tr.rows)
    throw AnalysisError(fmt::format("the record has {} samples, the segment needs {}", tr.rows, r.segment_first + n));
  r.analysis = analyse_segment(r.angle.segment(r.segment_first, n), o.sample_rate, o.padded_length, r.theory_hz,
                               r.theory_decay_s, o.fit_damped_sine);
  return r;
}

}  // namespace whip
