// The batch-parallel global search (optimize/batch_search.hpp): minima found,
// budgets kept, and a seed's points and result the same on 1, 2 or 3 threads,
// through the library and through the whip task's optimisation with its
// resumable log.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/studies/evaluation_log.hpp"
#include "apps/studies/task_study.hpp"
#include "core/error.hpp"
#include "optimize/batch_search.hpp"

using namespace whip;

namespace {

// A shifted, tilted quadratic valley in [-1, 2]^3 with its minimum (value 0) off-centre.
const Eigen::VectorXd& valley_centre() {
  static const Eigen::VectorXd c = (Eigen::VectorXd(3) << 0.31, -0.42, 1.17).finished();
  return c;
}
double valley(const Eigen::VectorXd& x) {
  const Eigen::VectorXd d = x - valley_centre();
  return d(0) * d(0) + 10 * (d(1) - 0.5 * d(0)) * (d(1) - 0.5 * d(0)) + 3 * d(2) * d(2);
}

struct Run {
  OptimizerResult result;
  std::vector<EvaluationRecord> records;
};

Run run_valley(const std::string& algorithm, int evaluations, unsigned seed, int threads, int population = 0) {
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(3, -1.0), hi = Eigen::VectorXd::Constant(3, 2.0);
  OptimizerOptions o;
  o.algorithm = algorithm;
  o.max_evaluations = evaluations;
  o.seed = seed;
  o.population = population;
  const Objective f = [](const Eigen::VectorXd& x, bool& ok) {
    ok = true;
    return valley(x);
  };
  Run run;
  run.result = minimize_batch(parallel_batch(f, threads), lo, hi, {}, o,
                              [&](const EvaluationRecord& r) { run.records.push_back(r); });
  return run;
}

void require_same_run(const Run& a, const Run& b) {
  REQUIRE(a.records.size() == b.records.size());
  for (std::size_t i = 0; i < a.records.size(); ++i) {
    REQUIRE(a.records[i].index == b.records[i].index);
    REQUIRE((a.records[i].params.array() == b.records[i].params.array()).all());
    REQUIRE(a.records[i].value == b.records[i].value);
  }
  REQUIRE((a.result.best_params.array() == b.result.best_params.array()).all());
  REQUIRE(a.result.best_value == b.result.best_value);
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("whip_test_batch_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

}  // namespace

TEST_CASE("batch search: CMA-ES, PSO and the ant colony approach a valley's minimum", "[batch]") {
  const Run cmaes = run_valley("cmaes", 600, 1, 1);
  REQUIRE(cmaes.result.evaluations == 600);  // its budget exactly (the last generation cut short)
  REQUIRE(static_cast<int>(cmaes.records.size()) == 600);
  REQUIRE(cmaes.result.best_value < 1e-8);
  REQUIRE((cmaes.result.best_params - valley_centre()).norm() < 1e-3);
  for (const std::string a : {"pso", "gaco"}) {
    const Run r = run_valley(a, 1000, 2, 1, 20);
    REQUIRE(r.result.evaluations == 1000);  // 50 whole generations of 20
    REQUIRE(r.result.best_value < 1e-3);
    REQUIRE(r.result.best_value == Approx(valley(r.result.best_params)));
  }
  const Run cut = run_valley("pso", 50, 2, 1, 20);  // two whole generations; the last 10 evaluations unused
  REQUIRE(cut.result.evaluations == 40);
  REQUIRE(cut.result.stop_reason.find("whole generations") != std::string::npos);
  for (std::size_t i = 0; i < cmaes.records.size(); ++i) REQUIRE(cmaes.records[i].index == static_cast<int>(i) + 1);
}

TEST_CASE("batch search: a seed's points and result do not depend on the thread count", "[batch]") {
  for (const std::string a : {"cmaes", "pso", "gaco"}) {
    const Run one = run_valley(a, 240, 7, 1, 12);
    require_same_run(one, run_valley(a, 240, 7, 2, 12));
    require_same_run(one, run_valley(a, 240, 7, 3, 12));
    const Run other = run_valley(a, 240, 8, 2, 12);  // another seed: other points
    REQUIRE((other.records.back().params.array() != one.records.back().params.array()).any());
  }
}

TEST_CASE("batch search: the batches run on several threads at once", "[batch]") {
  std::atomic<int> inside{0}, most{0};
  const Objective f = [&](const Eigen::VectorXd& x, bool& ok) {
    const int now = ++inside;
    for (int seen = most.load(); now > seen && !most.compare_exchange_weak(seen, now);) {
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(20);
    while (std::chrono::steady_clock::now() < until) {
    }
    --inside;
    ok = true;
    return x.squaredNorm();
  };
  const std::vector<Eigen::VectorXd> points(4, Eigen::VectorXd::Ones(2));
  const std::vector<BatchValue> v = parallel_batch(f, 2)(points);
  REQUIRE(v.size() == 4);
  for (const BatchValue& b : v) REQUIRE(b.value == 2.0);
  REQUIRE(most.load() == 2);
}

TEST_CASE("batch search: bad options name the quantity", "[batch]") {
  OptimizerOptions o;
  o.population = 8;  // direct-l has none
  REQUIRE_THROWS_WITH(o.validate(), Catch::StartsWith("population 8 with algorithm 'direct-l'"));
  o.algorithm = "cmaes";
  o.population = 1;
  REQUIRE_THROWS_WITH(o.validate(), Catch::StartsWith("population 1: expected >= 2"));
  studies::TaskOptimizationOptions t;
  t.threads = 2;  // NLopt's DIRECT-L evaluates one point at a time
  REQUIRE_THROWS_WITH(studies::optimization_threads(t, 5), Catch::StartsWith("threads 2 with algorithm 'direct-l'"));
  t.optimizer.algorithm = "cmaes";
  REQUIRE(studies::optimization_threads(t, 5) == 2);
  t.threads = 64;  // clamped to the population, 4 + floor(3 ln 5) = 8
  REQUIRE(studies::optimization_threads(t, 5) == 8);
}

TEST_CASE("batch search on the whip task: the same log on 1 and 2 threads, and a resume continues it", "[batch]") {
  studies::TaskSetupOptions so;
  so.model = studies::preset_task_model("short", TaskKind::planar);
  so.duration = 0.8;  // for speed: L* of the first 0.8 s
  const studies::TaskSetup s = studies::make_task(so);
  studies::TaskOptimizationOptions o;
  o.optimizer.algorithm = "cmaes";
  o.optimizer.max_evaluations = 20;
  o.optimizer.seed = 3;
  o.optimizer.population = 6;
  const std::string dir_one = scratch("one").string(), dir_two = scratch("two").string(),
                    dir_resumed = scratch("resumed").string();
  o.out_dir = dir_one;
  const studies::TaskOptimization one = studies::optimize_task(*s.task, o);
  REQUIRE(one.threads == 1);
  o.threads = 2;
  o.out_dir = dir_two;
  const studies::TaskOptimization two = studies::optimize_task(*s.task, o);
  REQUIRE(two.threads == 2);
  REQUIRE(one.result.evaluations() == 20);
  REQUIRE(one.result.best_value == two.result.best_value);
  REQUIRE((one.result.best_params.array() == two.result.best_params.array()).all());
  REQUIRE(one.best.L_star == two.best.L_star);
  const EvaluationLog a = studies::read_evaluations_csv(dir_one), b = studies::read_evaluations_csv(dir_two);
  REQUIRE(a.size() == 20);
  REQUIRE(b.size() == 20);
  for (std::size_t k = 0; k < a.size(); ++k) {
    REQUIRE((a.params[k].array() == b.params[k].array()).all());
    REQUIRE(a.values[k] == b.values[k]);
  }
  // 9 evaluations (one and a half generations) on 2 threads, then resumed to 20 on 1.
  o.out_dir = dir_resumed;
  o.optimizer.max_evaluations = 9;
  const studies::TaskOptimization part = studies::optimize_task(*s.task, o);
  REQUIRE(part.simulated == 9);
  o.optimizer.max_evaluations = 20;
  o.threads = 1;
  o.resume = true;
  const studies::TaskOptimization resumed = studies::optimize_task(*s.task, o);
  REQUIRE(resumed.replayed == 9);
  REQUIRE(resumed.simulated == 11);
  REQUIRE(resumed.result.best_value == one.result.best_value);
  REQUIRE((resumed.result.best_params.array() == one.result.best_params.array()).all());
  const EvaluationLog c = studies::read_evaluations_csv(dir_resumed);
  REQUIRE(c.size() == 20);
  for (std::size_t k = 0; k < c.size(); ++k) REQUIRE(c.values[k] == a.values[k]);
  // Another population is another run: its log is refused for resuming.
  o.optimizer.population = 7;
  REQUIRE_THROWS_AS(studies::optimize_task(*s.task, o), InputError);
  for (const std::string& d : {dir_one, dir_two, dir_resumed}) std::filesystem::remove_all(d);
}
