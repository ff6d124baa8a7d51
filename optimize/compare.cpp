#include "optimize/compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <fmt/format.h>

#include "core/error.hpp"

namespace whip {

void check_comparison_jobs(const std::vector<ComparisonJob>& jobs, int max_evaluations) {
  for (const ComparisonJob& j : jobs) {
    OptimizerOptions o;
    o.algorithm = j.algorithm;
    o.max_evaluations = max_evaluations;
    o.validate();
    if (!j.objective) throw InputError(fmt::format("comparison job {} / {} has no objective", j.problem, j.algorithm));
  }
}

ComparisonRun run_comparison_job(const ComparisonJob& job, int max_evaluations,
                                 const std::function<void(const EvaluationRecord&)>& on_evaluation) {
  ComparisonRun run;
  run.problem = job.problem;
  run.algorithm = job.algorithm;
  run.seed = job.seed;
  run.stochastic = algorithm_is_stochastic(job.algorithm);
  run.values.reserve(static_cast<std::size_t>(max_evaluations));
  OptimizerOptions o;
  o.algorithm = job.algorithm;
  o.max_evaluations = max_evaluations;
  o.seed = job.seed;
  run.result = minimize(job.objective, job.lower, job.upper, {}, o, [&](const EvaluationRecord& rec) {
    run.values.push_back(rec.value);
    run.ok.push_back(rec.ok ? 1 : 0);
    if (!rec.ok) ++run.failed;
    if (on_evaluation) on_evaluation(rec);
  });
  return run;
}

std::vector<double> best_so_far(const std::vector<double>& values) {
  std::vector<double> best(values.size());
  double b = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < values.size(); ++i) best[i] = b = std::min(b, values[i]);
  return best;
}

ValueSummary summarize(const std::vector<double>& values) {
  ValueSummary s;
  s.n = static_cast<int>(values.size());
  if (s.n == 0) return s;
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / s.n;
  s.min = *std::min_element(values.begin(), values.end());
  s.max = *std::max_element(values.begin(), values.end());
  if (s.n > 1) {
    double ss = 0.0;
    for (double v : values) ss += (v - s.mean) * (v - s.mean);
    s.sd = std::sqrt(ss / (s.n - 1));
  }
  return s;
}

}  // namespace whip
