// Derivative-free global optimisation through NLopt's C++ build (nlopt_cxx).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace whip {

// direct-l (GN_DIRECT_L), direct (GN_DIRECT), direct-l-rand, esch (GN_ESCH),
// ags (GN_AGS), isres (GN_ISRES), crs2 (GN_CRS2_LM), nelder-mead (LN_NELDERMEAD),
// sbplx (LN_SBPLX), bobyqa (LN_BOBYQA); and the batch algorithms of
// optimize/batch_search.hpp: cmaes, gaco, pso.
std::vector<std::string> optimizer_algorithms();
bool algorithm_is_stochastic(const std::string& name);

struct OptimizerOptions {
  std::string algorithm = "direct-l";
  int max_evaluations = 600;
  unsigned seed = 0;  // for the stochastic algorithms
  int population = 0;  // the batch algorithms' population (0: default_population); only for them
  void validate() const;  // throws InputError
};

struct EvaluationRecord {
  int index = 0;  // 1-based
  Eigen::VectorXd params;
  double value = 0.0;
  double wall_s = 0.0;
  bool ok = true;
  std::string phase = "global";  // "global", or "polish-K" for the K-th local start (1-based)
};

struct OptimizerResult {
  double best_value = 0.0;
  Eigen::VectorXd best_params;
  int evaluations = 0;
  double wall_s = 0.0;
  std::string algorithm;
  std::string stop_reason;
};

// The objective returns (value, ok); `on_evaluation` sees every evaluation as it completes.
using Objective = std::function<double(const Eigen::VectorXd& x, bool& ok)>;
using EvaluationCallback = std::function<void(const EvaluationRecord&)>;
// A batch of points evaluated together (optimize/batch_search.hpp): one value per point, in the points' order.
struct BatchValue {
  double value = 0.0;
  bool ok = true;
  double wall_s = 0.0;
};
using BatchObjective = std::function<std::vector<BatchValue>(const std::vector<Eigen::VectorXd>& points)>;

// Minimises within [lower, upper] from x0 (the midpoint when empty); a batch
// algorithm evaluates its batches one point after the other.
OptimizerResult minimize(const Objective& objective, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                         Eigen::VectorXd x0, const OptimizerOptions& options, const EvaluationCallback& on_evaluation = {});

// Global then local: after the global run, a local derivative-free method
// (bobyqa, sbplx or nelder-mead) from each of the `starts` best distinct global
// points, `evaluations` in all, split evenly. Two points are distinct when some
// coordinate differs by more than `min_separation` of its bound's width.
struct PolishOptions {
  std::string algorithm;  // empty: no polish
  int evaluations = 0;
  int starts = 1;
  double min_separation = 0.05;
  void validate() const;  // throws InputError
};

struct PolishedResult {
  OptimizerResult global;
  std::vector<OptimizerResult> local;  // one per start
  std::vector<Eigen::VectorXd> starts;
  double best_value = 0.0;
  Eigen::VectorXd best_params;
  std::string best_phase = "global";
  int evaluations() const;
  int local_evaluations() const;
  double wall_s() const;
};

// Records carry their phase and one running index over both phases. A batch
// algorithm's global phase evaluates its batches with `batch` (e.g.
// parallel_batch, optimize/batch_search.hpp), one point after the other with
// `objective` when `batch` is empty; the polish always uses `objective`.
PolishedResult minimize_and_polish(const Objective& objective, const Eigen::VectorXd& lower,
                                   const Eigen::VectorXd& upper, Eigen::VectorXd x0, const OptimizerOptions& options,
                                   const PolishOptions& polish, const EvaluationCallback& on_evaluation = {},
                                   const BatchObjective& batch = {});

// The best `count` points of `records` that are pairwise distinct (see PolishOptions).
std::vector<Eigen::VectorXd> best_distinct_points(std::vector<EvaluationRecord> records, const Eigen::VectorXd& lower,
                                                  const Eigen::VectorXd& upper, int count, double min_separation);

}  // namespace whip
