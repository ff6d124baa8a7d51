// The ball shoulder (issue 37) against MuJoCo 2.2.2: the arm exported with a
// MuJoCo ball joint (qpos its quaternion (w, x, y, z), qvel the body rates, our
// conventions) gives our qacc, M and energies at random states, and the tip
// over a 1 s controlled run of the spatial task.
#include <catch2/catch.hpp>

#include "apps/mujoco/mj_crosscheck.hpp"
#include "core/builders.hpp"
#include "core/io/mjcf.hpp"
#include "core/presets.hpp"
#include "optimize/thesis_data.hpp"

using namespace whip;

namespace {

Model ball_arm() {
  WhipSpec w = preset("fitted").whip;
  w.spatial = true;
  w.node_radius = default_spatial_node_radius;
  ArmSpec arm;
  arm.shoulder = Shoulder::ball;
  return build_model(w, ArmKind::spatial, arm);
}

}  // namespace

TEST_CASE("the ball shoulder exports as a MuJoCo ball joint with our qacc, M and energies", "[mujoco][ball]") {
  const Model model = ball_arm();
  const std::string xml = write_mjcf(model);
  REQUIRE(xml.find("<joint name=\"shoulder\" type=\"ball\"") != std::string::npos);
  mujoco::StateDraw draw;  // rotation vectors and hinge angles ~ U(-pi, pi) per entry, qd ~ U(-5, 5)
  const mujoco::DynamicsCheck d = mujoco::check_dynamics(model, draw);
  CAPTURE(d.draws, d.max_cond, d.qacc_max_rel_err, d.mass_matrix_max_rel_err, d.energy_max_rel_err);
  REQUIRE(d.states == 100);
  REQUIRE(d.qacc_max_rel_err <= 1e-9);
  REQUIRE(d.mass_matrix_max_rel_err <= 1e-12);
  REQUIRE(d.energy_max_rel_err <= 1e-12);
}

TEST_CASE("the ball shoulder's controlled 1 s run: MuJoCo's tip within 1e-9 m of ours", "[mujoco][ball]") {
  const Model model = ball_arm();
  TaskOptions o;
  o.gains = ImpedanceGains::spatial();
  o.target = default_target(model, TaskKind::spatial, 1);
  o.duration = 1.0;
  const WhipTask task(model, TaskKind::spatial, o);
  for (int target : {1, 2, 3}) {
    const mujoco::TaskCheck r = mujoco::check_task(task, thesis_optimum("spatial", "fitted", target).params_vector());
    CAPTURE(target, r.tip_diff_1s_m, r.tip_diff_end_m, r.L_star_ours, r.L_star_mujoco);
    REQUIRE(r.tip_diff_1s_m <= 1e-9);
  }
}
