// The authors' later targets T4-T6, their movements, their hit criterion and
// the symmetric K (issue 38; optimize/authors_data.hpp, optimize/hit.hpp).
// Independent evidence: their own files (tests/data, BSD-3) imported, and the
// value MuJoCo 2.2.2 gives for T4's movement on that file (0.04983 m, the issue;
// tests/mujoco/test_authors_files.cpp re-runs MuJoCo on all three).
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <tuple>

#include "apps/studies/sensitivity_study.hpp"
#include "apps/studies/task_study.hpp"
#include "core/error.hpp"
#include "core/io/mjcf_import.hpp"
#include "dynamics/kinematics.hpp"
#include "optimize/authors_data.hpp"
#include "optimize/hit.hpp"
#include "tests/model_compare.hpp"

using namespace whip;
using whip::test::max_model_difference;

namespace {

const std::string kData = WHIP_TEST_DATA_DIR;

// The fitted whip on the spatial arm with the authors' r = 0.02 m spheres, at target `index`.
studies::TaskSetup authors_preset_task(int index, TaskObjectiveKind objective = TaskObjectiveKind::L_star) {
  studies::TaskSetupOptions s;
  s.kind = TaskKind::spatial;
  s.model = studies::fitted_task_model(TaskKind::spatial);
  s.model.whip.node_radius = 0.02;
  s.target_index = index;
  s.objective = objective;
  return studies::make_task(s);
}

std::string authors_file(int index) { return kData + "/3D_model_w_whip_T" + std::to_string(index) + ".xml"; }

}  // namespace

TEST_CASE("targets 4-6 are the authors' file positions, at full reach", "[authors]") {
  const Vec3 expected[] = {{2.385, 0.0, 0.0}, {1.68644, 1.68644, 0.0}, {1.1925, 1.1925, 1.68644}};
  const Model m = studies::fitted_task_model(TaskKind::spatial).build();
  for (int k = 4; k <= 6; ++k) {
    CAPTURE(k);
    const Vec3 t = default_target(m, TaskKind::spatial, k);
    REQUIRE(t == expected[k - 4]);
    REQUIRE(*load_mjcf_file(authors_file(k)).config.target == t);  // their geom_target
    // At full reach (2.385 m = 0.294 + 0.291 + 25 x 0.072), to the files' 5-6 digits: the floor is 0.
    REQUIRE(std::abs(t.norm() - full_reach(m)) <= 2e-5);
  }
  REQUIRE_THROWS_WITH(default_target(m, TaskKind::spatial, 7), Catch::Contains("target index 7"));
  REQUIRE_THROWS_WITH(default_target(m, TaskKind::spatial, 0), Catch::Contains("target index 0"));
  REQUIRE_THROWS_WITH(authors_movement(7), Catch::Contains("target index 7"));
  REQUIRE(authors_movement(4).size() == 9);
  REQUIRE(authors_movement(6)[8] == 0.5245);  // D of their row 6
}

TEST_CASE("the authors' T4-T6 files import as the preset at r = 0.02 and give its L* to 1e-12 m", "[authors][mjcf]") {
  for (int k = 4; k <= 6; ++k) {
    CAPTURE(k);
    const studies::TaskSetup preset = authors_preset_task(k);
    studies::TaskSetupOptions f;
    f.kind = TaskKind::spatial;
    f.model = load_mjcf_file(authors_file(k)).config;
    const studies::TaskSetup file = studies::make_task(f);
    REQUIRE(max_model_difference(*preset.model, *file.model) <= 1e-15);
    REQUIRE(preset.task->options().target == file.task->options().target);
    const TaskEvaluation a = preset.task->evaluate(authors_movement(k));
    const TaskEvaluation b = file.task->evaluate(authors_movement(k));
    REQUIRE(a.ok);
    REQUIRE(b.ok);
    CAPTURE(a.L_star, b.L_star, a.t_star);
    REQUIRE(std::abs(a.L_star - b.L_star) <= 1e-12);
    // MuJoCo 2.2.2 on the authors' T4 file: 0.04983 m (the independent number).
    if (k == 4) REQUIRE(std::abs(a.L_star - 0.04983) <= 5e-6);
  }
}

TEST_CASE("the hit objective: T4's movement hits; the distance is the last 15 nodes' minimum", "[authors][hit]") {
  const studies::TaskSetup s = authors_preset_task(4, TaskObjectiveKind::hit);
  const WhipTask& task = *s.task;
  REQUIRE(task.options().hit.nodes == 15);
  REQUIRE(task.options().hit.radius == 0.05);
  // An independent minimum: every step's state, each node's mass by point_position (no Data).
  const Model& m = task.model();
  const std::vector<int>& nodes = m.summary.node_bodies;
  double d_min = 1e300;
  const TaskSampleFn sample = [&](const TaskSample& x) {
    for (std::size_t n = nodes.size() - 15; n < nodes.size(); ++n)
      d_min = std::min(d_min, (point_position(m, x.q, nodes[n], m.inertia[nodes[n]].com) - task.options().target).norm());
  };
  const TaskEvaluation e = task.evaluate(authors_movement(4), sample, 1);
  REQUIRE(e.ok);
  REQUIRE(e.hit_measured);
  CAPTURE(e.hit_distance, e.t_hit_distance, e.hit_node, e.L_star, d_min);
  REQUIRE(std::abs(e.hit_distance - d_min) <= 1e-12);
  REQUIRE(e.hit_distance <= e.L_star + 1e-12);  // the tip is the last node (placed by another path)
  REQUIRE(e.hit);
  REQUIRE(e.objective == 0.0);
  REQUIRE(e.hit_node >= 11);
  REQUIRE(e.hit_node <= 25);
  // The L* objective does not measure it; a far movement misses and scores its distance.
  REQUIRE_FALSE(authors_preset_task(4).task->evaluate(authors_movement(4)).hit_measured);
  Eigen::VectorXd far = authors_movement(4);
  far[4] = 0.1 * 3.141592653589793;  // phi_1f at its lower bound: the arm hardly swings
  const TaskEvaluation miss = task.evaluate(far);
  REQUIRE(miss.ok);
  REQUIRE_FALSE(miss.hit);
  REQUIRE(miss.hit_distance > 0.05);
  REQUIRE(miss.objective == miss.hit_distance);
  HitCriterion bad;
  bad.nodes = 0;
  REQUIRE_THROWS_WITH(validate(bad), Catch::Contains("hit nodes 0"));
}

TEST_CASE("the symmetric stiffness matrix is the authors' K_4DOF, with B = 0.05 K", "[authors]") {
  const ImpedanceGains g = symmetric_gains(ImpedanceGains::spatial());
  Eigen::Matrix4d theirs;  // their modules/constants.py K_4DOF
  theirs << 17.40, 6.85, -7.75, 8.40, 6.85, 33.0, 3.70, 0.00, -7.75, 3.70, 27.7, 0.00, 8.40, 0.00, 0.00, 23.2;
  REQUIRE((g.K - theirs).cwiseAbs().maxCoeff() <= 1e-14);
  REQUIRE((g.B - 0.05 * theirs).cwiseAbs().maxCoeff() <= 1e-15);
  studies::TaskSetupOptions s;
  s.kind = TaskKind::spatial;
  s.model = studies::fitted_task_model(TaskKind::spatial);
  s.stiffness_matrix = StiffnessMatrix::symmetric;
  REQUIRE(studies::make_task(s).task->options().gains.K == g.K);
  REQUIRE(parse_stiffness_matrix("thesis") == StiffnessMatrix::thesis);
  REQUIRE_THROWS_WITH(parse_stiffness_matrix("sym"), Catch::Contains("stiffness matrix 'sym'"));
  REQUIRE(parse_task_objective("hit") == TaskObjectiveKind::hit);
}

TEST_CASE("the sensitivity study's interval: its edges hit, the first misses beyond them do not", "[authors][sensitivity]") {
  const studies::TaskSetup s = authors_preset_task(4, TaskObjectiveKind::hit);
  const WhipTask& task = *s.task;
  const Eigen::VectorXd base = authors_movement(4);
  studies::SensitivityOptions o;
  o.step = 0.01;  // coarse and capped: a few evaluations (the study's default is 0.001 x 500)
  o.max_steps = 8;
  o.parameters = {7};  // phi_4f
  o.threads = 2;
  const studies::SensitivityResult r = studies::run_sensitivity(task, base, o);
  REQUIRE(r.base.hit);
  REQUIRE(r.rows.size() == 1);
  const studies::SensitivityRow& row = r.rows[0];
  REQUIRE(row.name == "phi_4f");
  CAPTURE(r.lower(row), r.upper(row), row.down.stop, row.up.stop, row.down.first_miss, row.up.first_miss);
  // Direct evaluations at the edges and one step beyond them.
  for (const auto& [edge, search, sign] : {std::tuple{r.lower(row), row.down, -1}, std::tuple{r.upper(row), row.up, 1}}) {
    Eigen::VectorXd x = base;
    x[7] = edge;
    REQUIRE(task.evaluate(x).hit);
    if (search.stop == "miss") {
      x[7] = base[7] + sign * search.first_miss * o.step;
      REQUIRE(search.first_miss == search.last_hit + 1);
      const TaskEvaluation beyond = task.evaluate(x);
      REQUIRE_FALSE(beyond.hit);
      REQUIRE(beyond.hit_distance == search.miss_distance);
    } else {
      REQUIRE(search.stop == "cap");
      REQUIRE(search.last_hit == o.max_steps);
    }
  }
  REQUIRE(r.evaluations == 1 + row.down.evaluations + row.up.evaluations);
  // Bad options, and a task without the hit objective.
  o.step = 0.0;
  REQUIRE_THROWS_WITH(studies::run_sensitivity(task, base, o), Catch::Contains("sensitivity step 0"));
  o.step = 0.01;
  o.max_steps = 0;
  REQUIRE_THROWS_WITH(studies::run_sensitivity(task, base, o), Catch::Contains("sensitivity max steps 0"));
  o.max_steps = 1;
  o.parameters = {9};
  REQUIRE_THROWS_WITH(studies::run_sensitivity(task, base, o), Catch::Contains("parameter index 9"));
  REQUIRE_THROWS_WITH(studies::run_sensitivity(*authors_preset_task(4).task, base, o), Catch::Contains("hit objective"));
}
