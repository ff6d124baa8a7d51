// Our engine against MuJoCo 2.2 (the acceptance of docs/mujoco-crosscheck.md):
// qacc and M at random states, energies, MuJoCo's implicit-damping Euler step,
// the release study and the whip task at the thesis's optima.
#include <catch2/catch.hpp>

#include <limits>

#include "apps/mujoco/mj_crosscheck.hpp"
#include "apps/mujoco/mj_run.hpp"
#include "core/builders.hpp"
#include "core/presets.hpp"
#include "integrators/semi_implicit_euler.hpp"
#include "optimize/thesis_data.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;
using whip::test::fitted_model;

TEST_CASE("qacc, M and the energies agree with mj_forward, mj_fullM and mjData.energy", "[mujoco]") {
  struct Case {
    const char* name;
    Model model;
    bool stress;  // point-mass spatial nodes: M is singular at beta = +-pi/2, cond(M) reaches the 1e8 bound
  };
  const Case cases[] = {{"planar, fixed pivot", fitted_model(ArmKind::none, false, 0.0), false},
                        {"planar + arm", fitted_model(ArmKind::planar, false, 0.0), false},
                        {"spatial, fixed pivot", fitted_model(ArmKind::none, true, 0.012), false},
                        {"spatial + arm", fitted_model(ArmKind::spatial, true, 0.012), false},
                        {"spatial point masses + arm", fitted_model(ArmKind::spatial, true, 0.0), true}};
  for (const Case& c : cases) {
    mujoco::StateDraw draw;  // q ~ U(-pi, pi), qd ~ U(-5, 5), tau ~ U(-1, 1), cond(M) <= 1e8
    const mujoco::DynamicsCheck d = mujoco::check_dynamics(c.model, draw);
    CAPTURE(c.name, d.draws, d.max_cond, d.qacc_max_rel_err, d.qacc_worst_cond, d.mass_matrix_max_rel_err,
            d.energy_max_rel_err);
    REQUIRE(d.states == 100);
    // Two backward-stable solutions (O(n) ABA, MuJoCo's factorised M) differ by
    // at most about cond(M) eps. The acceptance bound 1e-9 holds where cond(M)
    // stays below ~1e6 (the sphere radius keeps spatial M well conditioned);
    // the stress case reaches cond 1e8 and gets the cond eps bound itself.
    const double eps = std::numeric_limits<double>::epsilon();
    REQUIRE(d.qacc_max_rel_err <= (c.stress ? d.max_cond * eps : 1e-9));
    // M is a sum of products, no solve: a few ulps of its largest entry.
    REQUIRE(d.mass_matrix_max_rel_err <= 1e-12);
    REQUIRE(d.energy_max_rel_err <= 1e-12);
  }
}

TEST_CASE("MuJoCo's Euler integrates damping implicitly, as our semi-implicit Euler does", "[mujoco]") {
  // Heavy damping, so that (M + hB)^-1 and M^-1 give visibly different steps.
  const Model model = build_model(WhipSpec::uniform(5, 0.1, 0.01, 0.5, 0.2), ArmKind::none);
  const double h = 1e-3;
  Eigen::VectorXd q0(5), qd0(5);
  q0 << 0.3, -0.2, 0.1, 0.4, -0.5;
  qd0 << 1.0, -2.0, 0.5, 3.0, -1.0;
  mujoco::MujocoRun mj(model, h, q0);
  mj.mj().set_state(q0, qd0);
  mj.step();
  Eigen::VectorXd q_mj, qd_mj;
  mj.mj().get_state(q_mj, qd_mj);
  for (bool explicit_damping : {false, true}) {
    SemiImplicitEuler ours(System(model, Inputs{}), h, explicit_damping);
    ours.reset(0.0, q0, qd0);
    REQUIRE(ours.step().ok());
    const double dqd = (ours.qd() - qd_mj).cwiseAbs().maxCoeff();
    CAPTURE(explicit_damping, dqd);
    if (explicit_damping)
      REQUIRE(dqd > 1e-3);  // the ablation is not MuJoCo's scheme
    else
      REQUIRE(dqd <= 1e-10 * qd_mj.cwiseAbs().maxCoeff());  // one step: round-off only
  }
}

TEST_CASE("the release study's energy series agree with MuJoCo's", "[mujoco][slow]") {
  const Model model = build_model(WhipSpec::uniform(5, 0.1, 0.1, 0.0, 0.0), ArmKind::none);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(5);
  q0[0] = 0.3;
  const mujoco::ReleaseCheck c = mujoco::check_release(model, q0, 60.0, 1e-4, 200);
  CAPTURE(c.energy_max_rel_err, c.drift_ours, c.drift_mujoco, c.tip_diff_1s_m, c.q_diff_end_rad);
  REQUIRE(c.samples == 3001);
  REQUIRE(c.energy_max_rel_err <= 1e-8);
  REQUIRE(std::abs(c.drift_ours - c.drift_mujoco) <= 1e-8);
  REQUIRE(c.tip_diff_1s_m <= 1e-9);
}

TEST_CASE("the whip task at the thesis's optima: the same tip and L* under both engines", "[mujoco][slow]") {
  struct Case {
    const char* task;
    const char* whip;
    int target;
  };
  for (const Case& c : {Case{"planar", "fitted", 1}, Case{"planar", "short", 1}, Case{"spatial", "fitted", 1}}) {
    const bool spatial = std::string(c.task) == "spatial";
    WhipSpec w = preset(c.whip).whip;
    w.spatial = spatial;
    if (spatial) w.node_radius = default_spatial_node_radius;
    const Model model = build_model(w, spatial ? ArmKind::spatial : ArmKind::planar);
    const TaskKind kind = spatial ? TaskKind::spatial : TaskKind::planar;
    TaskOptions o;
    o.gains = spatial ? ImpedanceGains::spatial() : ImpedanceGains::planar();
    o.target = default_target(model, kind, c.target);
    const WhipTask task(model, kind, o);
    const mujoco::TaskCheck r = mujoco::check_task(task, thesis_optimum(c.task, c.whip, c.target).params_vector());
    CAPTURE(c.task, c.whip, r.tip_diff_1s_m, r.tip_diff_end_m, r.L_star_ours, r.L_star_mujoco, r.t_star_ours,
            r.t_star_mujoco);
    REQUIRE(r.tip_diff_1s_m <= 1e-6);
    REQUIRE(std::abs(r.L_star_ours - r.L_star_mujoco) <= 1e-5);
  }
}

TEST_CASE("the 1e-12 placeholder inertia alone moves MuJoCo's tip, slightly", "[mujoco][slow]") {
  // Why the cross-check sets the placeholders to 0: the planar fitted whip at
  // its optimum, MuJoCo with and without the placeholder, tip at 1 s.
  const Model model = fitted_model(ArmKind::planar, false, 0.0);
  TaskOptions o;
  o.gains = ImpedanceGains::planar();
  o.target = default_target(model, TaskKind::planar);
  const WhipTask task(model, TaskKind::planar, o);
  Vec3 tip[2];
  for (bool exact : {false, true}) {
    TaskInputs s = task.inputs(thesis_optimum("planar", "fitted", 1).params_vector());
    mujoco::MujocoRun run(model, 1e-4, s.q0, s.inputs.torque, o.target, exact);
    run.run(10001);  // site_xpos is then the state after 10000 steps (t = 1 s)
    tip[exact ? 1 : 0] = run.mj().tip();
  }
  const double moved = (tip[0] - tip[1]).norm();
  CAPTURE(moved);
  REQUIRE(moved > 0.0);
  REQUIRE(moved < 1e-7);
}
