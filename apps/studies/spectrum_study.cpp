#include "apps/studies/spectrum_study.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "apps/studies/chain_record.hpp"
#include "core/checked_number.hpp"
#include "core/error.hpp"

namespace whip::studies {

std::vector<DampingRun> damping_runs(const ModelConfig& base, const std::vector<double>& dampings,
                                     bool figure_columns) {
  std::vector<DampingRun> runs;
  if (!dampings.empty()) {
    for (double b : dampings) {
      check_non_negative(b, "damping");
      DampingRun r{b, base};
      r.config.whip.damping.assign(r.config.whip.damping.size(), b);
      runs.push_back(std::move(r));
    }
    return runs;
  }
  const std::vector<double>& b0 = base.whip.damping;
  const bool undamped = std::all_of(b0.begin(), b0.end(), [](double b) { return b == 0.0; });
  const std::vector<double> scales =
      figure_columns && !undamped ? std::vector<double>{0.0, 0.5, 1.0} : std::vector<double>{1.0};
  for (double s : scales) {
    DampingRun r{s * base.whip.damping.front(), base};
    for (double& b : r.config.whip.damping) b *= s;
    runs.push_back(std::move(r));
  }
  return runs;
}

std::vector<SpectrumRun> run_spectrum_study(const SpectrumStudyOptions& o) {
  o.experiment.validate();
  check_uniform_sampling(o.integrator, o.experiment.sample_rate);
  std::vector<SpectrumRun> runs;
  for (const DampingRun& d : o.runs) {
    try {
      runs.push_back({d.damping, run_spectrum_experiment(d.config, o.integrator, o.experiment)});
    } catch (const AnalysisError& err) {
      throw NumericalError(fmt::format("b = {:g}: {}", d.damping, err.what()));
    }
  }
  return runs;
}

}  // namespace whip::studies
