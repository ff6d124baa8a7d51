// The robust objective (issue 34, item 4; optimize/robust_objective.hpp): the
// mean or the worst task value over motor-noise draws. Independent evidence:
// each draw's value recomputed with WhipTask::evaluate at the perturbed
// movement, the draws' statistics against the normal they come from, the
// same numbers on 1 and 2 threads, and the optimiser's reported value equal
// to the statistic re-evaluated at its optimum.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include "apps/studies/task_study.hpp"
#include "core/error.hpp"
#include "core/presets.hpp"
#include "optimize/robust_objective.hpp"

using namespace whip;

namespace {

studies::TaskSetup short_task(double duration) {
  studies::TaskSetupOptions o;
  o.model = studies::preset_task_model("short", TaskKind::planar);
  o.duration = duration;
  return studies::make_task(o);
}

Eigen::VectorXd movement() {
  Eigen::VectorXd x(5);
  x << -1.44, 1.36, 1.41, 0.0, 0.63;
  return x;
}

}  // namespace

TEST_CASE("robust draws: the same normals for every movement, the noise's standard deviation", "[robust]") {
  const studies::TaskSetup s = short_task(0.5);
  RobustOptions o;
  o.noise = {0.02, 0.005};
  const Eigen::VectorXd x = movement(), y = x + Eigen::VectorXd::Constant(5, 0.1);
  double sum2_angle = 0.0, sum2_d = 0.0;
  const int n = 500;
  for (int k = 0; k < n; ++k) {
    const Eigen::VectorXd dx = robust_draw(*s.task, x, o, k) - x, dy = robust_draw(*s.task, y, o, k) - y;
    REQUIRE((dx - dy).cwiseAbs().maxCoeff() < 1e-15);  // common random numbers
    for (int j = 0; j < 4; ++j) sum2_angle += dx[j] * dx[j];
    sum2_d += dx[4] * dx[4];
  }
  REQUIRE(robust_draw(*s.task, x, o, 3) != robust_draw(*s.task, x, o, 4));
  RobustOptions seeded = o;
  seeded.seed = 1;
  REQUIRE(robust_draw(*s.task, x, seeded, 3) != robust_draw(*s.task, x, o, 3));
  // 2,000 and 500 squared normals: the sample standard deviation within 10 % (> 4 standard errors).
  REQUIRE(std::sqrt(sum2_angle / (4.0 * n)) == Approx(0.02).epsilon(0.10));
  REQUIRE(std::sqrt(sum2_d / n) == Approx(0.005).epsilon(0.10));
}

TEST_CASE("robust objective: each draw's L* recomputed, mean and worst, 1 and 2 threads", "[robust]") {
  const studies::TaskSetup s = short_task(1.2);
  RobustOptions o;
  o.draws = 6;
  o.threads = 1;
  const Eigen::VectorXd x = movement();
  const RobustEvaluation one = evaluate_robust(*s.task, x, o);
  o.threads = 2;
  const RobustEvaluation two = evaluate_robust(*s.task, x, o);
  REQUIRE(one.values == two.values);
  REQUIRE(one.value == two.value);
  REQUIRE(one.failed == 0);
  double sum = 0.0, worst = 0.0;
  for (int k = 0; k < o.draws; ++k) {
    const TaskEvaluation e = s.task->evaluate(robust_draw(*s.task, x, o, k));
    REQUIRE(e.ok);
    REQUIRE(one.values[static_cast<std::size_t>(k)] == e.L_star);
    sum += e.L_star;
    worst = std::max(worst, e.L_star);
  }
  REQUIRE(one.value == Approx(sum / o.draws).epsilon(1e-15));
  o.statistic = RobustStatistic::worst;
  REQUIRE(evaluate_robust(*s.task, x, o).value == worst);
  // The nominal movement is not one of the draws: its L* differs from all of them.
  const double nominal = s.task->evaluate(x).L_star;
  REQUIRE(std::none_of(one.values.begin(), one.values.end(), [&](double v) { return v == nominal; }));
  bool ok = false;
  REQUIRE(robust_objective(*s.task, o)(x, ok) == worst);
  REQUIRE(ok);
}

TEST_CASE("robust objective: a draw left without a movement fails alone; bad options are refused", "[robust]") {
  const studies::TaskSetup s = short_task(0.5);
  RobustOptions o;
  o.draws = 40;
  o.noise = {0.0, 0.6};  // D = 0.63 with sigma 0.6 s: about 15 % of the draws have D <= 0
  o.threads = 2;
  const RobustEvaluation r = evaluate_robust(*s.task, movement(), o);
  REQUIRE(r.failed > 0);
  REQUIRE(r.failed < o.draws);
  REQUIRE(std::count(r.values.begin(), r.values.end(), failed_evaluation_penalty) == r.failed);
  bool ok = true;
  robust_objective(*s.task, o)(movement(), ok);
  REQUIRE_FALSE(ok);
  for (auto bad : {RobustOptions{RobustStatistic::mean, 0}, RobustOptions{RobustStatistic::mean, 10001}}) {
    REQUIRE_THROWS_AS(bad.validate(), InputError);
  }
  RobustOptions none = o;
  none.noise = {0.0, 0.0};
  REQUIRE_THROWS_WITH(none.validate(), Catch::Contains("robust angle noise 0"));
  none.noise = {std::nan(""), 0.0};
  REQUIRE_THROWS_AS(none.validate(), InputError);
  REQUIRE_THROWS_WITH(parse_robust_statistic("median"), Catch::Contains("expected mean or worst"));
}

TEST_CASE("optimize_task with a robust objective: it minimises the statistic, and reports the nominal L*", "[robust]") {
  const studies::TaskSetup s = short_task(1.2);
  studies::TaskOptimizationOptions o;
  o.optimizer.max_evaluations = 12;
  RobustOptions r;
  r.draws = 3;
  r.threads = 2;
  o.robust = r;
  const studies::TaskOptimization opt = studies::optimize_task(*s.task, o);
  REQUIRE(opt.robust);
  REQUIRE(opt.robust->value == opt.result.best_value);
  REQUIRE(opt.robust->value == evaluate_robust(*s.task, opt.result.best_params, r).value);
  REQUIRE(opt.best.L_star == s.task->evaluate(opt.result.best_params).L_star);
  REQUIRE(opt.best.L_star != opt.result.best_value);
  // Another engine with the robust objective is refused.
  o.engine = studies::TaskOptimizationOptions::Engine{"engine test\n", [&](const Eigen::VectorXd& x) {
                                                        return s.task->evaluate(x);
                                                      }};
  REQUIRE_THROWS_AS(studies::optimize_task(*s.task, o), InputError);
}
