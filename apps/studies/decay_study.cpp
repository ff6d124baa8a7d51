#include "apps/studies/decay_study.hpp"

#include <cmath>
#include <numeric>

#include "apps/studies/chain_record.hpp"
#include "core/error.hpp"

namespace whip::studies {

DecayStudyResult run_decay_study(const DecayStudyOptions& o) {
  require_fixed_pivot_chain(o.model, "the decay fit");
  if (o.angle && o.tip_offset) throw InputError("release angle and tip offset both given: expected one of them");
  DecayStudyResult r;
  r.whip_length = std::accumulate(o.model.whip.length.begin(), o.model.whip.length.end(), 0.0);
  DecayExperimentOptions e = o.experiment;
  e.angle = o.angle ? *o.angle : release_angle_for_tip_offset(o.tip_offset.value_or(o.default_tip_offset), r.whip_length);
  r.angle = e.angle;
  r.tip_offset = r.whip_length * std::sin(e.angle);
  r.duration = e.duration;
  r.sample_rate = e.sample_rate;
  try {
    r.result = run_decay_experiment(o.model, o.integrator, e);
  } catch (const AnalysisError& err) {
    throw NumericalError(err.what());
  }
  return r;
}

}  // namespace whip::studies
