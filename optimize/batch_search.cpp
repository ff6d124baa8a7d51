#include "optimize/batch_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <utility>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>
#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/pso_gen.hpp>
#include <pagmo/batch_evaluators/member_bfe.hpp>
#include <pagmo/bfe.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "core/error.hpp"
#include "core/io/parallel.hpp"

namespace whip {
namespace {

using Clock = std::chrono::steady_clock;

// The run's bookkeeping: the budget, the best point, the records in order.
struct BatchRun {
  const BatchObjective* objective = nullptr;
  const EvaluationCallback* on_evaluation = nullptr;
  int budget = 0;
  int count = 0;
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x;

  int left() const { return budget - count; }
  std::vector<double> evaluate(const std::vector<Eigen::VectorXd>& points) {
    const std::vector<BatchValue> values = (*objective)(points);
    if (values.size() != points.size()) throw Error("batch objective: one value per point expected");
    std::vector<double> out(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      ++count;
      if (values[i].value < best) {
        best = values[i].value;
        best_x = points[i];
      }
      if (*on_evaluation)
        (*on_evaluation)(EvaluationRecord{count, points[i], values[i].value, values[i].wall_s, values[i].ok});
      out[i] = values[i].value;
    }
    return out;
  }
};

int restarts_stall_generations(int n, int lambda) { return 10 + (10 * n + lambda - 1) / lambda; }

// ---- CMA-ES in [0,1]^n (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016) ----
// One CMA-ES run from `start` (in [0,1]^n) until the budget's end or, with
// `stall` > 0, until its best has not improved by 1e-9 for `stall` generations
// or its spread is below 1e-6 box widths (then true: a restart may follow).
bool run_cmaes(BatchRun& run, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const Eigen::VectorXd& start,
               int lambda, std::mt19937_64& rng, int stall) {
  const int n = static_cast<int>(lower.size());
  const Eigen::VectorXd width = (upper - lower).cwiseMax(1e-300);
  const int mu = lambda / 2;
  Eigen::VectorXd w(mu);
  for (int i = 0; i < mu; ++i) w(i) = std::log((lambda + 1) / 2.0) - std::log(i + 1.0);
  w /= w.sum();
  const double mueff = 1.0 / w.squaredNorm(), dn = n;
  const double cc = (4 + mueff / dn) / (dn + 4 + 2 * mueff / dn), cs = (mueff + 2) / (dn + mueff + 5);
  const double c1 = 2 / ((dn + 1.3) * (dn + 1.3) + mueff);
  const double cmu = std::min(1 - c1, 2 * (mueff - 2 + 1 / mueff) / ((dn + 2) * (dn + 2) + mueff));
  const double damps = 1 + 2 * std::max(0.0, std::sqrt((mueff - 1) / (dn + 1)) - 1) + cs;
  const double chi_n = std::sqrt(dn) * (1 - 1 / (4 * dn) + 1 / (21 * dn * dn));
  Eigen::VectorXd mean = start, pc = Eigen::VectorXd::Zero(n), ps = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd C = Eigen::MatrixXd::Identity(n, n), B = C;
  Eigen::VectorXd D = Eigen::VectorXd::Ones(n);
  double sigma = 0.3, best = std::numeric_limits<double>::infinity();
  int since_best = 0;
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int generation = 1; run.left() > 0; ++generation) {
    const int m = std::min(lambda, run.left());
    std::vector<Eigen::VectorXd> y(static_cast<std::size_t>(m)), x(y.size());
    std::vector<double> outside(y.size());
    for (int k = 0; k < m; ++k) {
      Eigen::VectorXd z(n);
      for (int i = 0; i < n; ++i) z(i) = normal(rng);
      y[k] = mean + sigma * (B * D.asDiagonal() * z);
      const Eigen::VectorXd clipped = y[k].cwiseMax(0.0).cwiseMin(1.0);  // the point evaluated
      outside[k] = (y[k] - clipped).squaredNorm();
      x[k] = lower + clipped.cwiseProduct(width);
    }
    std::vector<double> f = run.evaluate(x);
    if (m < lambda) return false;  // the budget's end
    const double generation_best = *std::min_element(f.begin(), f.end());
    since_best = generation_best < best - 1e-9 ? 0 : since_best + 1;
    best = std::min(best, generation_best);
    // Ranked by the value at the clipped point plus the squared distance outside
    // the box (in box widths): the distribution stays that of its samples, and
    // its mean is drawn back into the box, close to an optimum on a bound.
    for (int k = 0; k < m; ++k) f[k] += outside[k];
    std::vector<int> order(static_cast<std::size_t>(lambda));
    for (int k = 0; k < lambda; ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return f[a] < f[b]; });
    const Eigen::VectorXd old = mean;
    mean.setZero();
    for (int i = 0; i < mu; ++i) mean += w(i) * y[order[i]];
    const Eigen::VectorXd step = (mean - old) / sigma;
    const Eigen::MatrixXd c_inv_sqrt = B * D.cwiseInverse().asDiagonal() * B.transpose();
    ps = (1 - cs) * ps + std::sqrt(cs * (2 - cs) * mueff) * (c_inv_sqrt * step);
    const double ps_norm = ps.norm() / std::sqrt(1 - std::pow(1 - cs, 2.0 * generation));
    const double hsig = ps_norm / chi_n < 1.4 + 2 / (dn + 1) ? 1.0 : 0.0;
    pc = (1 - cc) * pc + hsig * std::sqrt(cc * (2 - cc) * mueff) * step;
    Eigen::MatrixXd rank_mu = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < mu; ++i) {
      const Eigen::VectorXd d = (y[order[i]] - old) / sigma;
      rank_mu += w(i) * d * d.transpose();
    }
    C = (1 - c1 - cmu) * C + c1 * (pc * pc.transpose() + (1 - hsig) * cc * (2 - cc) * C) + cmu * rank_mu;
    sigma *= std::exp((cs / damps) * (ps.norm() / chi_n - 1));
    sigma = std::min(sigma, 1.0);  // never wider than the box
    C = 0.5 * (C + C.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(C);
    B = eig.eigenvectors();
    D = eig.eigenvalues().cwiseMax(1e-30).cwiseSqrt();
    if (stall > 0 && (since_best >= stall || sigma * D.maxCoeff() < 1e-6)) return true;
  }
  return false;
}

// cmaes: one run from x0. cmaes-ipop: restarts (Auger and Hansen 2005), each
// from a uniform random point with twice the population, while budget is left.
void run_cmaes_restarts(BatchRun& run, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                        const Eigen::VectorXd& x0, int lambda, unsigned seed, bool restarts) {
  const int n = static_cast<int>(lower.size());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Eigen::VectorXd start = ((x0 - lower).array() / (upper - lower).cwiseMax(1e-300).array()).matrix();
  const auto stall = [n](int l) { return restarts_stall_generations(n, l); };
  while (run.left() > 0 && run_cmaes(run, lower, upper, start, lambda, rng, restarts ? stall(lambda) : 0)) {
    for (int i = 0; i < n; ++i) start(i) = unit(rng);
    lambda *= 2;
  }
}

// ---- pagmo2: a problem whose batch fitness is the run's batch ----
struct PagmoProblem {
  BatchRun* run = nullptr;
  Eigen::VectorXd lower, upper;

  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return batch_fitness(x); }
  pagmo::vector_double batch_fitness(const pagmo::vector_double& dvs) const {
    const std::size_t n = static_cast<std::size_t>(lower.size());
    std::vector<Eigen::VectorXd> points(dvs.size() / n);
    for (std::size_t k = 0; k < points.size(); ++k)
      points[k] = Eigen::Map<const Eigen::VectorXd>(dvs.data() + k * n, static_cast<Eigen::Index>(n));
    return run->evaluate(points);
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {{lower.data(), lower.data() + lower.size()}, {upper.data(), upper.data() + upper.size()}};
  }
};

// The first population: x0, then uniform points in the box (seeded), one batch.
pagmo::population first_population(const pagmo::problem& prob, BatchRun& run, const Eigen::VectorXd& lower,
                                   const Eigen::VectorXd& upper, const Eigen::VectorXd& x0, int size, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::VectorXd> points(static_cast<std::size_t>(size), x0);
  for (std::size_t k = 1; k < points.size(); ++k)
    for (Eigen::Index i = 0; i < x0.size(); ++i) points[k](i) = lower(i) + unit(rng) * (upper(i) - lower(i));
  const std::vector<double> f = run.evaluate(points);
  pagmo::population pop(prob, 0u, seed);
  for (std::size_t k = 0; k < points.size(); ++k)
    pop.push_back(pagmo::vector_double(points[k].data(), points[k].data() + points[k].size()), {f[k]});
  return pop;
}

void run_pagmo(BatchRun& run, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const Eigen::VectorXd& x0,
               const std::string& name, int size, unsigned seed) {
  const pagmo::problem prob{PagmoProblem{&run, lower, upper}};
  pagmo::population pop = first_population(prob, run, lower, upper, x0, size, seed);
  const auto generations = static_cast<unsigned>(run.left() / size);
  if (generations == 0) return;
  pagmo::algorithm algo;
  if (name == "pso") {
    pagmo::pso_gen a(generations, 0.7298, 2.05, 2.05, 0.5, 5u, 2u, 4u, false, seed);
    a.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
    algo = pagmo::algorithm{a};
  } else {
    pagmo::gaco a(generations, static_cast<unsigned>(size), 1.0, 0., 0.01, 1u, 7u, 100000u, 100000u, 0., false, seed);
    a.set_bfe(pagmo::bfe{pagmo::member_bfe{}});
    algo = pagmo::algorithm{a};
  }
  algo.evolve(pop);
}

}  // namespace

std::vector<std::string> batch_algorithms() { return {"cmaes", "cmaes-ipop", "gaco", "pso"}; }

bool is_batch_algorithm(const std::string& name) {
  const std::vector<std::string> names = batch_algorithms();
  return std::find(names.begin(), names.end(), name) != names.end();
}

int default_population(const std::string& name, int n) {
  if (name == "cmaes" || name == "cmaes-ipop") return 4 + static_cast<int>(std::floor(3 * std::log(std::max(1, n))));
  return name == "gaco" ? 63 : 20;
}

BatchObjective parallel_batch(const Objective& objective, int threads) {
  return [objective, threads](const std::vector<Eigen::VectorXd>& points) {
    std::vector<BatchValue> out(points.size());
    parallel_for(static_cast<int>(points.size()), threads, [&](int k) {
      const auto start = Clock::now();
      bool ok = true;
      BatchValue& v = out[static_cast<std::size_t>(k)];
      v.value = objective(points[static_cast<std::size_t>(k)], ok);
      v.ok = ok;
      v.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    });
    return out;
  };
}

OptimizerResult minimize_batch(const BatchObjective& objective, const Eigen::VectorXd& lower,
                               const Eigen::VectorXd& upper, Eigen::VectorXd x0, const OptimizerOptions& options,
                               const EvaluationCallback& on_evaluation) {
  options.validate();
  if (!is_batch_algorithm(options.algorithm))
    throw InputError(fmt::format("algorithm '{}': expected a batch algorithm ({})", options.algorithm,
                                 fmt::join(batch_algorithms(), ", ")));
  if (x0.size() == 0) x0 = 0.5 * (lower + upper);
  const int n = static_cast<int>(lower.size());
  const int size = options.population > 0 ? options.population : default_population(options.algorithm, n);
  BatchRun run;
  run.objective = &objective;
  run.on_evaluation = &on_evaluation;
  run.budget = options.max_evaluations;
  const auto start = Clock::now();
  if (options.algorithm == "cmaes" || options.algorithm == "cmaes-ipop")
    run_cmaes_restarts(run, lower, upper, x0, size, options.seed, options.algorithm == "cmaes-ipop");
  else
    run_pagmo(run, lower, upper, x0, options.algorithm, std::min(size, options.max_evaluations), options.seed);
  OptimizerResult result;
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.best_value = run.best;
  result.best_params = run.best_x;
  result.evaluations = run.count;
  result.algorithm = options.algorithm;
  result.stop_reason = run.count == run.budget ? "evaluation budget reached"
                                               : fmt::format("{} whole generations of {} done", options.algorithm, size);
  return result;
}

}  // namespace whip
