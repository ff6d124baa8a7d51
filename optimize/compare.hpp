// Appendix C: several NLopt algorithms on the same problems, the stochastic
// ones over several seeds, each run independent of the others. NLopt's
// random state is thread-local (Debian's libnlopt_cxx), and minimize() seeds
// it in the thread that runs, so each run's result depends only on its job,
// not on the thread count or the order the runs happen to finish in.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimize/optimizer.hpp"

namespace whip {

struct ComparisonJob {
  std::string problem;    // e.g. the whip preset
  std::string algorithm;  // see optimizer_algorithms()
  unsigned seed = 0;
  Objective objective;  // must be safe to call from several threads at once
  Eigen::VectorXd lower, upper;
  double cost = 1.0;  // relative cost of one evaluation: the costliest jobs are handed out first
};

struct ComparisonRun {
  std::string problem, algorithm;
  unsigned seed = 0;
  bool stochastic = false;
  OptimizerResult result;
  std::vector<double> values;  // L of evaluation 1, 2, ...
  std::vector<char> ok;
  int failed = 0;
};

// Checks the jobs (algorithm, budget, objective): throws InputError naming the job.
void check_comparison_jobs(const std::vector<ComparisonJob>& jobs, int max_evaluations);
// One job's run with `max_evaluations`; `on_evaluation` is called after each
// evaluation (apps/studies/optimizer_comparison.hpp runs the jobs on the point runner).
ComparisonRun run_comparison_job(const ComparisonJob& job, int max_evaluations,
                                 const std::function<void(const EvaluationRecord&)>& on_evaluation = {});

// best_so_far[k] = min(values[0..k]).
std::vector<double> best_so_far(const std::vector<double>& values);

struct ValueSummary {
  int n = 0;
  double mean = 0.0, sd = 0.0, min = 0.0, max = 0.0;  // sd: sample standard deviation (N - 1); 0 when n == 1
};
ValueSummary summarize(const std::vector<double>& values);

}  // namespace whip
