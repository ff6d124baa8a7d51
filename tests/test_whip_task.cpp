// The planar whip task: the objective on a hand-checked trajectory, the arm held
// still by gravity compensation, and the thesis's optima (table 7.3).
#include <catch2/catch.hpp>

#include "core/presets.hpp"
#include "dynamics/kinematics.hpp"
#include "optimize/whip_task.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;

namespace {

TaskOptions planar_options(const Model& model) { return make_task_options(model, TaskKind::planar); }

Eigen::VectorXd params(std::initializer_list<double> v) {
  Eigen::VectorXd p(static_cast<Eigen::Index>(v.size()));
  int i = 0;
  for (double x : v) p[i++] = x;
  return p;
}

}  // namespace

TEST_CASE("planar target sits 0.01 m beyond the reach", "[task]") {
  const Model model = build_model(preset("fitted").whip, ArmKind::planar);
  const Vec3 target = default_target(model, TaskKind::planar);
  REQUIRE(target.x() == Approx(0.294 + 0.291 + 25 * whip::test::fitted_node().l + 0.01).epsilon(1e-15));
  REQUIRE(target.y() == 0.0);
  REQUIRE(target.z() == 0.0);
}

TEST_CASE("make_task_options gives complete options for either kind", "[task]") {
  for (const TaskKind kind : {TaskKind::planar, TaskKind::spatial}) {
    const bool spatial = kind == TaskKind::spatial;
    WhipSpec whip = preset("short").whip;
    whip.spatial = spatial;
    const Model model = build_model(whip, spatial ? ArmKind::spatial : ArmKind::planar);
    const TaskOptions o = make_task_options(model, kind, spatial ? 2 : 1);
    CHECK(o.gains.K.rows() == model.summary.arm_dof);
    CHECK(o.gains.K.isApprox(task_gains(kind).K));
    CHECK(o.gains.B.isApprox(task_gains(kind).B));
    CHECK(o.target.isApprox(default_target(model, kind, spatial ? 2 : 1)));
    CHECK(o.duration == 3.0);
    CHECK(o.activation_time == 0.1);
    // The task accepts them as they are and evaluates the midpoint of its bounds.
    const WhipTask task(model, kind, o);
    Eigen::VectorXd lower, upper;
    task_bounds(kind, lower, upper);
    CHECK_NOTHROW(task.check_parameters(0.5 * (lower + upper)));
  }
  CHECK(task_gains(TaskKind::planar).K.rows() == 2);
  CHECK(task_gains(TaskKind::spatial).K.rows() == 4);
}

TEST_CASE("a held posture gives the hand-computed objective and keeps the arm still", "[task]") {
  // phi_i = phi_f: gravity compensation balances the arm with the whip hanging
  // straight down, so nothing moves; the tip sits whip_length below the hand.
  const Model model = build_model(preset("fitted").whip, ArmKind::planar);
  WhipTask task(model, TaskKind::planar, planar_options(model));
  const double a = -0.9, b = 1.1;
  const Eigen::VectorXd p = params({a, b, a, b, 0.8});
  double worst_arm = 0.0;
  const TaskEvaluation e = task.evaluate(
      p, [&](const TaskSample& s) {
        if (s.t <= 1.0) worst_arm = std::max(worst_arm, std::max(std::abs(s.q[0] - a), std::abs(s.q[1] - b)));
      });
  REQUIRE(e.ok);
  REQUIRE(worst_arm < 1e-9);
  // Hand at L1 (sin a, -cos a) + L2 (sin(a+b), -cos(a+b)) in (x, z).
  const Vec3 hand(0.294 * std::sin(a) + 0.291 * std::sin(a + b), 0.0, -0.294 * std::cos(a) - 0.291 * std::cos(a + b));
  const Vec3 tip = hand + Vec3(0.0, 0.0, -25 * whip::test::fitted_node().l);
  const Vec3 target(0.294 + 0.291 + 1.8 + 0.01, 0.0, 0.0);
  REQUIRE(e.L_star == Approx((tip - target).norm()).epsilon(1e-9));
  REQUIRE((e.tip_at_min - tip).norm() < 1e-9);
}

TEST_CASE("the thesis's planar optima reproduce (table 7.3, within 0.002 m)", "[task][slow]") {
  struct Case {
    const char* preset;
    Eigen::VectorXd p;
    double L;
  };
  const Case cases[] = {{"short", params({-1.312, 1.670, 1.565, 0.000, 0.667}), 0.032},
                        {"fitted", params({-1.367, 0.015, 1.571, 0.054, 0.810}), 0.015}};
  for (const Case& c : cases) {
    const Model model = build_model(preset(c.preset).whip, ArmKind::planar);
    WhipTask task(model, TaskKind::planar, planar_options(model));
    const TaskEvaluation e = task.evaluate(c.p);
    CAPTURE(c.preset, e.L_star, e.t_star);
    REQUIRE(e.ok);
    REQUIRE(std::abs(e.L_star - c.L) <= 0.002);
  }
}

TEST_CASE("an unstable but bounded task run is a failed evaluation with its time and cause", "[task]") {
  // The explicit-damping ablation (semi-implicit Euler with the joint dampers
  // integrated explicitly) on the fitted whip: h max eig(M^-1 B) > 2, outside
  // explicit Euler's stability interval, yet |qd| stays below the 1e6 rad/s
  // bound. Only the energy balance of the one run loop catches it (issue 13).
  const Model model = build_model(preset("fitted").whip, ArmKind::planar);
  const Eigen::VectorXd p = params({-1.367, 0.015, 1.571, 0.054, 0.810});  // table 7.5's optimum
  TaskOptions o = planar_options(model);
  o.integrator.explicit_damping = true;

  // Without the balance check the unstable run is scored as a result: |qd| stays bounded.
  TaskOptions unchecked = o;
  unchecked.integrator.divergence.energy_tolerance = 0.0;
  const TaskEvaluation blind = WhipTask(model, TaskKind::planar, unchecked).evaluate(p);
  CAPTURE(blind.message, blind.L_star);
  CHECK(blind.ok);

  const TaskEvaluation e = WhipTask(model, TaskKind::planar, o).evaluate(p);
  CAPTURE(e.message, e.failure_time, e.steps);
  REQUIRE_FALSE(e.ok);
  CHECK(e.cause == "energy balance");
  CHECK(e.failure_time > 0.0);
  CHECK(e.failure_time < 3.0);
  CHECK(e.message.find("energy balance violated") != std::string::npos);
  CHECK(e.L_star == failed_evaluation_penalty);

  // The same movement with implicit damping (MuJoCo's) passes the same policy.
  const TaskEvaluation good = WhipTask(model, TaskKind::planar, planar_options(model)).evaluate(p);
  CAPTURE(good.message);
  CHECK(good.ok);
  CHECK(good.L_star == Approx(0.015216).margin(2e-6));
}
