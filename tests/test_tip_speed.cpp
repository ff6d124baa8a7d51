// The tip-speed objective (issue 19, acceptance 3): 0 on a whip held still; on a
// moving chain it equals the largest |v_tip| over the trajectory CSV (whose
// tip_vx..tip_vz come from the body velocities, another kinematic path than the
// objective's Jacobian); a run the divergence policy stops is a failed
// evaluation, never a large speed.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <catch2/catch.hpp>

#include "apps/studies/task_study.hpp"
#include "core/presets.hpp"
#include "optimize/task_objective.hpp"
#include "optimize/whip_task.hpp"

using namespace whip;

namespace {

Eigen::VectorXd params(std::initializer_list<double> v) {
  Eigen::VectorXd p(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) p[i++] = x;
  return p;
}

TaskOptions speed_options(const Model& model) {
  TaskOptions o = make_task_options(model, TaskKind::planar);
  o.objective = TaskObjectiveKind::tip_speed;
  return o;
}

// The largest |(tip_vx, tip_vy, tip_vz)| over the rows of a trajectory CSV, and the row count.
double csv_max_tip_speed(const std::filesystem::path& path, long& rows) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::string> header;
  double best = 0.0;
  rows = 0;
  int vx = -1;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (header.empty()) {
      header = cells;
      for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == "tip_vx") vx = static_cast<int>(i);
      REQUIRE(vx >= 0);
      REQUIRE(header[static_cast<std::size_t>(vx) + 1] == "tip_vy");
      REQUIRE(header[static_cast<std::size_t>(vx) + 2] == "tip_vz");
      continue;
    }
    const auto at = [&](int k) { return std::stod(cells[static_cast<std::size_t>(vx + k)]); };
    best = std::max(best, Vec3(at(0), at(1), at(2)).norm());
    ++rows;
  }
  return best;
}

}  // namespace

TEST_CASE("tip-speed objective: a whip held still has tip speed 0", "[task][tip-speed]") {
  const Model model = build_model(preset("fitted").whip, ArmKind::planar);
  TaskOptions o = speed_options(model);
  o.duration = 1.0;
  const WhipTask task(model, TaskKind::planar, o);
  for (const Eigen::VectorXd& p : {params({0.0, 0.0, 0.0, 0.0, 0.5}), params({-0.9, 1.1, -0.9, 1.1, 0.8})}) {
    const TaskEvaluation e = task.evaluate(p);
    CAPTURE(p.transpose(), e.message, e.tip_speed_max);
    REQUIRE(e.ok);
    REQUIRE(e.tip_speed_measured);
    CHECK(e.tip_speed_max <= 1e-9);  // round-off of gravity compensation against the hanging whip
    CHECK(e.objective == -e.tip_speed_max);
  }
  // Arm and whip straight down: every force is along the chain, so nothing moves at all.
  CHECK(task.evaluate(params({0.0, 0.0, 0.0, 0.0, 0.5})).tip_speed_max == 0.0);
}

TEST_CASE("tip-speed objective: the peak equals the largest |v_tip| of the trajectory CSV", "[task][tip-speed]") {
  const Model model = build_model(preset("fitted").whip, ArmKind::planar);
  TaskOptions o = speed_options(model);
  o.duration = 0.8;
  const WhipTask task(model, TaskKind::planar, o);
  const Eigen::VectorXd p = params({-1.367, 0.015, 1.571, 0.054, 0.5});
  const auto dir = std::filesystem::temp_directory_path() / ("whip_test_tip_speed_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto csv = dir / "trajectory.csv";
  const double h = o.integrator.dt;
  const studies::TaskRun run = studies::evaluate_task(task, p, csv.string(), 1.0 / h);  // every step
  const TaskEvaluation& e = run.evaluation;
  REQUIRE(e.ok);
  long rows = 0;
  const double from_csv = csv_max_tip_speed(csv, rows);
  std::filesystem::remove_all(dir);
  CAPTURE(e.tip_speed_max, from_csv, e.t_tip_speed_max, rows);
  CHECK(rows == e.steps + 1);
  CHECK(e.tip_speed_max > 5.0);  // the whip does move: several m/s at the tip
  CHECK(std::abs(e.tip_speed_max - from_csv) <= 1e-12 * e.tip_speed_max);
  CHECK(e.t_tip_speed_max > o.activation_time);
  CHECK(e.objective == -e.tip_speed_max);
  // The objective the optimisers see: the negated speed, ok.
  bool ok = false;
  CHECK(task_objective(task)(p, ok) == -e.tip_speed_max);
  CHECK(ok);
  // The L* objective measures nothing unless asked, and its L* is the same.
  TaskOptions lo = o;
  lo.objective = TaskObjectiveKind::L_star;
  const TaskEvaluation l = WhipTask(model, TaskKind::planar, lo).evaluate(p);
  CHECK_FALSE(l.tip_speed_measured);
  CHECK(l.objective == l.L_star);
  CHECK(l.L_star == e.L_star);
}

TEST_CASE("tip-speed objective: a diverging run is a failed evaluation, not a large speed", "[task][tip-speed]") {
  // The explicit-damping ablation (test_whip_task.cpp): unstable yet bounded;
  // only the energy balance stops it. Unchecked, it scores a faster tip than the stable run.
  const Model model = build_model(preset("fitted").whip, ArmKind::planar);
  const Eigen::VectorXd p = params({-1.367, 0.015, 1.571, 0.054, 0.810});
  TaskOptions o = speed_options(model);
  o.integrator.explicit_damping = true;
  TaskOptions unchecked = o;
  unchecked.integrator.divergence.energy_tolerance = 0.0;
  const TaskEvaluation blind = WhipTask(model, TaskKind::planar, unchecked).evaluate(p);
  const TaskEvaluation good = WhipTask(model, TaskKind::planar, speed_options(model)).evaluate(p);
  REQUIRE(blind.ok);
  REQUIRE(good.ok);
  CAPTURE(blind.tip_speed_max, good.tip_speed_max);
  CHECK(blind.tip_speed_max > 2 * good.tip_speed_max);  // what a maximiser would exploit

  const WhipTask checked(model, TaskKind::planar, o);
  const TaskEvaluation e = checked.evaluate(p);
  CAPTURE(e.message);
  REQUIRE_FALSE(e.ok);
  CHECK(e.cause == "energy balance");
  CHECK_FALSE(e.tip_speed_measured);
  CHECK(e.tip_speed_max == 0.0);
  CHECK(e.objective == failed_evaluation_penalty);
  bool ok = true;
  CHECK(task_objective(checked)(p, ok) == failed_evaluation_penalty);  // worse than any speed (-|v| < 0)
  CHECK_FALSE(ok);
}
