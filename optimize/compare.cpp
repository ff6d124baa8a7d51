#include "optimize/compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <numeric>

#include <fmt/format.h>

#include "core/error.hpp"
#include "optimize/parallel.hpp"

namespace whip {

std::vector<ComparisonRun> run_comparison(const std::vector<ComparisonJob>& jobs, int max_evaluations, int threads,
                                          const std::function<void(int, const EvaluationRecord&)>& on_evaluation) {
  for (const ComparisonJob& j : jobs) {
    OptimizerOptions o;
    o.algorithm = j.algorithm;
    o.max_evaluations = max_evaluations;
    o.validate();
    if (!j.objective) throw InputError(fmt::format("comparison job {} / {} has no objective", j.problem, j.algorithm));
  }
  // Hand out the costliest jobs first (shorter makespan); results stay in job order.
  std::vector<int> order(jobs.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return jobs[static_cast<std::size_t>(a)].cost > jobs[static_cast<std::size_t>(b)].cost; });
  std::vector<ComparisonRun> runs(jobs.size());
  std::mutex callback_mutex;
  parallel_for(static_cast<int>(jobs.size()), threads, [&](int slot) {
    const int index = order[static_cast<std::size_t>(slot)];
    const ComparisonJob& job = jobs[static_cast<std::size_t>(index)];
    ComparisonRun& run = runs[static_cast<std::size_t>(index)];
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
      if (on_evaluation) {
        const std::lock_guard<std::mutex> lock(callback_mutex);
        on_evaluation(index, rec);
      }
    });
  });
  return runs;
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
