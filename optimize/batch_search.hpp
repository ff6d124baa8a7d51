// Batch-parallel global search: each generation's points are asked for together,
// evaluated together (on threads: parallel_batch), and their results consumed
// in the batch's order, so a run's points and result depend on its seed only,
// never on the thread count.
//   cmaes  CMA-ES (Hansen's (mu/mu_w, lambda) with rank-one and rank-mu updates)
//          in the box scaled to [0,1]^n, samples clipped to the box, from x0
//          with sigma 0.3; its own code, as pagmo 2.18's cmaes evaluates one
//          point at a time.
//   cmaes-ipop  the same with restarts (IPOP): when a run's best has not improved
//          for 10 + ceil(10 n / lambda) generations, or its spread is below 1e-6
//          box widths, a new run starts from a uniform random point with twice
//          the population, while the budget lasts.
//   pso    pagmo2's generational particle swarm (pso_gen), each generation one batch.
//   gaco   pagmo2's extended ant colony (gaco), each generation one batch.
// The evaluation budget is exact for cmaes (its last generation is cut short);
// pso and gaco run whole generations: a budget that is no whole number of
// generations leaves the remainder unused (OptimizerResult::evaluations says so).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimize/optimizer.hpp"

namespace whip {

// cmaes, cmaes-ipop, gaco, pso.
std::vector<std::string> batch_algorithms();
bool is_batch_algorithm(const std::string& name);
// The population (the batch size) `name` uses for `n` parameters when
// OptimizerOptions::population is 0: cmaes (the first run's) 4 + floor(3 ln n), pso 20, gaco 63.
int default_population(const std::string& name, int n);

// Evaluates the points with `objective` on `threads` threads (<= 0: all
// cores), each result in its point's slot. The objective must be thread-safe.
BatchObjective parallel_batch(const Objective& objective, int threads);

// Minimises with a batch algorithm (options.algorithm one of batch_algorithms())
// within [lower, upper] from x0 (the midpoint when empty; cmaes's mean, the
// others' first individual). `on_evaluation` sees every evaluation, in order,
// after its batch.
OptimizerResult minimize_batch(const BatchObjective& objective, const Eigen::VectorXd& lower,
                               const Eigen::VectorXd& upper, Eigen::VectorXd x0, const OptimizerOptions& options,
                               const EvaluationCallback& on_evaluation = {});

}  // namespace whip
