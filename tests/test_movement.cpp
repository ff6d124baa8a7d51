// Movement families (optimize/movement.hpp, control/windowed_oscillation.hpp),
// the global-then-local optimiser and the closest approach between steps.
#include <catch2/catch.hpp>

#include <random>

#include "core/constants.hpp"
#include "core/presets.hpp"
#include "optimize/movement.hpp"
#include "optimize/optimizer.hpp"
#include "optimize/whip_task.hpp"

using namespace whip;

namespace {

constexpr TaskKind kKinds[] = {TaskKind::planar, TaskKind::spatial};
constexpr MovementFamily kFamilies[] = {MovementFamily::single, MovementFamily::two, MovementFamily::oscillation};

Eigen::VectorXd random_point(const MovementSpace& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd p(s.size());
  for (int i = 0; i < s.size(); ++i) p[i] = s.lower[i] + u(rng) * (s.upper[i] - s.lower[i]);
  return p;
}

WhipTask short_task(const Model& model, MovementFamily family, IntegratorKind integrator, double duration) {
  TaskOptions o;
  o.gains = ImpedanceGains::planar();
  o.target = default_target(model, TaskKind::planar);
  o.duration = duration;
  o.integrator.kind = integrator;
  if (integrator == IntegratorKind::cvode) {  // tight enough that the step sequence moves L* by < 1e-9 m
    o.integrator.rtol = 1e-11;
    o.integrator.atol = 1e-13;
  }
  o.movement = family;
  return WhipTask(model, TaskKind::planar, o);
}

// A single movement and the same movement written in another family.
const Eigen::VectorXd single_params = (Eigen::VectorXd(5) << -1.3, 1.2, 1.5, 0.2, 0.61234).finished();  // t0 + D off the output grid (see below)

Eigen::VectorXd as_two(const Eigen::VectorXd& s) {  // phi_m = phi_f: Delta2 = 0
  Eigen::VectorXd p(9);
  p << s.head(2), s.segment(2, 2), s.segment(2, 2), s[4], 0.4123, 0.30077;
  return p;
}

Eigen::VectorXd as_oscillation(const Eigen::VectorXd& s) {  // amplitude 0
  Eigen::VectorXd p(9);
  p << s, 0.0, 0.0, 2.5, 1.0;
  return p;
}

}  // namespace

TEST_CASE("the single family's bounds in data/ are tables 7.2 and 8.1", "[movement]") {
  for (TaskKind k : kKinds) {
    Eigen::VectorXd lo, hi;
    task_bounds(k, lo, hi);
    const MovementSpace s = movement_space(k, MovementFamily::single);
    REQUIRE(s.lower == lo);
    REQUIRE(s.upper == hi);
    REQUIRE(s.names == task_parameter_names(k));
  }
}

TEST_CASE("every family's zero-torque trajectory starts and ends at rest", "[movement]") {
  std::mt19937 rng(7);
  for (TaskKind k : kKinds)
    for (MovementFamily f : kFamilies) {
      const MovementSpace s = movement_space(k, f);
      REQUIRE(static_cast<int>(s.names.size()) == s.size());
      Eigen::VectorXd phi(s.arm_dof()), phid(s.arm_dof());
      for (int trial = 0; trial < 50; ++trial) {
        const Eigen::VectorXd p = random_point(s, rng);
        const double t0 = 0.1;
        const ZeroTorqueTrajectory z = s.trajectory(p, t0);
        const double end = s.end_time(p, t0);
        REQUIRE(end <= 3.0);
        for (double t : {0.0, t0, end, 3.0}) {
          z.evaluate(t, phi, phid);
          REQUIRE(phid.cwiseAbs().maxCoeff() <= 1e-12);
        }
        z.evaluate(t0, phi, phid);
        REQUIRE((phi - p.head(s.arm_dof())).cwiseAbs().maxCoeff() <= 1e-12);
      }
    }
}

TEST_CASE("the two-submovement bounds keep every posture inside the joint range", "[movement]") {
  std::mt19937 rng(11);
  for (TaskKind k : kKinds) {
    const MovementSpace s = movement_space(k, MovementFamily::two);
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::VectorXd p = random_point(s, rng);
      REQUIRE(joint_range_violation(s.trajectory(p, 0.1), s.joint_lower, s.joint_upper, 0.0, 3.0, 1e-3) <= 1e-15);
    }
    // The corners too: the fastest second submovement starting with the first.
    Eigen::VectorXd p = s.upper;
    const int n = s.arm_dof();
    p.head(n) = s.lower.head(n);
    p.segment(n, n) = s.upper.segment(n, n);
    p.segment(2 * n, n) = s.lower.segment(2 * n, n);
    p[3 * n + 1] = 0.0;
    p[3 * n + 2] = s.lower[3 * n + 2];
    REQUIRE(joint_range_violation(s.trajectory(p, 0.1), s.joint_lower, s.joint_upper, 0.0, 3.0, 1e-4) <= 1e-15);
  }
}

TEST_CASE("a windowed oscillation matches its closed form and its derivative", "[movement]") {
  WindowedOscillation o{(Eigen::VectorXd(2) << 0.3, -0.2).finished(), 2.0, 0.7, 0.1, 0.8};
  Eigen::VectorXd phi = Eigen::VectorXd::Zero(2), phid = Eigen::VectorXd::Zero(2);
  const double t = 0.37, u = (t - 0.1) / 0.8;
  o.accumulate(t, phi, phid);
  const double w = std::pow(std::sin(pi * u), 2);
  REQUIRE(phi[0] == Approx(0.3 * w * std::sin(2 * pi * 2.0 * (t - 0.1) + 0.7)).epsilon(1e-14));
  const double h = 1e-6;
  Eigen::VectorXd a = Eigen::VectorXd::Zero(2), b = Eigen::VectorXd::Zero(2), ad(2), bd(2);
  ad.setZero();
  bd.setZero();
  o.accumulate(t + h, a, ad);
  o.accumulate(t - h, b, bd);
  REQUIRE(((a - b) / (2 * h) - phid).cwiseAbs().maxCoeff() < 1e-8);
}

TEST_CASE("two with Delta2 = 0 and oscillation with amplitude 0 equal single", "[movement][task]") {
  const Model model = build_model(preset("short").whip, ArmKind::planar);
  // (CVODE stops with CV_TOO_CLOSE when a breakpoint falls on an output time k h, e.g. t0 + D = 0.7:
  // a limitation of integrators/cvode, whence D = 0.61234 and b2_frac = 0.4123 here.
  // The symplectic integrator's Newton iteration does not converge on this whip at h = 1e-4, with any family.)
  for (IntegratorKind ik : {IntegratorKind::semi_implicit_euler, IntegratorKind::rk4, IntegratorKind::cvode}) {
    INFO(to_string(ik));
    const double T = 1.2;
    const TaskEvaluation single = short_task(model, MovementFamily::single, ik, T).evaluate(single_params);
    const TaskEvaluation two = short_task(model, MovementFamily::two, ik, T).evaluate(as_two(single_params));
    const TaskEvaluation osc = short_task(model, MovementFamily::oscillation, ik, T).evaluate(as_oscillation(single_params));
    INFO(single.message);
    REQUIRE(single.ok);
    REQUIRE(two.ok);
    REQUIRE(osc.ok);
    if (ik == IntegratorKind::cvode) {  // the extra breakpoints change CVODE's step sequence
      REQUIRE(std::abs(two.L_star - single.L_star) <= 1e-9);
      REQUIRE(std::abs(osc.L_star - single.L_star) <= 1e-9);
    } else {  // bit for bit
      REQUIRE(two.L_star == single.L_star);
      REQUIRE(two.t_star == single.t_star);
      REQUIRE(two.tip_at_min == single.tip_at_min);
      REQUIRE(osc.L_star == single.L_star);
      REQUIRE(osc.tip_at_min == single.tip_at_min);
    }
  }
}

TEST_CASE("an oscillation that leaves the joint range is a failed evaluation", "[movement]") {
  const Model model = build_model(preset("short").whip, ArmKind::planar);
  const WhipTask osc = short_task(model, MovementFamily::oscillation, IntegratorKind::semi_implicit_euler, 1.0);
  Eigen::VectorXd q = as_oscillation(single_params);
  q[1] = 0.05;  // phi_2i near its lower limit 0
  q[6] = 0.4;   // A_2
  const TaskEvaluation e = osc.evaluate(q);
  REQUIRE_FALSE(e.ok);
  REQUIRE(e.message.find("joint range") != std::string::npos);
}

TEST_CASE("the closest approach between steps is at most the step minimum and within one step's travel", "[task]") {
  const Model model = build_model(preset("short").whip, ArmKind::planar);
  const WhipTask task = short_task(model, MovementFamily::single, IntegratorKind::semi_implicit_euler, 1.2);
  const TaskEvaluation e = task.evaluate(single_params);
  REQUIRE(e.ok);
  REQUIRE(e.L_star_continuous <= e.L_star);
  REQUIRE(std::abs(e.t_star_continuous - e.t_star) <= 1e-4);
  // Halving the step brings the step minimum towards the continuous one.
  TaskOptions fine = task.options();
  fine.integrator.dt = 1e-5;
  const TaskEvaluation f = WhipTask(model, TaskKind::planar, fine).evaluate(single_params);
  REQUIRE(std::abs(f.L_star_continuous - e.L_star_continuous) < std::abs(f.L_star - e.L_star) + 1e-4);
}

TEST_CASE("global then local: the polish starts from distinct global points and labels its phase", "[optimizer]") {
  // A quadratic with its minimum off DIRECT's grid.
  const Eigen::VectorXd lo = Eigen::VectorXd::Constant(3, -1.0), hi = Eigen::VectorXd::Constant(3, 2.0);
  const Eigen::VectorXd xs = (Eigen::VectorXd(3) << 0.123, -0.456, 0.789).finished();
  const Objective f = [&](const Eigen::VectorXd& x, bool& ok) {
    ok = true;
    return (x - xs).squaredNorm();
  };
  OptimizerOptions g;
  g.max_evaluations = 60;
  PolishOptions p;
  p.algorithm = "bobyqa";
  p.evaluations = 101;
  p.starts = 2;
  std::vector<EvaluationRecord> seen;
  const PolishedResult r = minimize_and_polish(f, lo, hi, {}, g, p, [&](const EvaluationRecord& e) { seen.push_back(e); });
  REQUIRE(r.starts.size() == 2);
  REQUIRE((r.starts[0] - r.starts[1]).cwiseAbs().maxCoeff() > 0.05 * 3.0);
  REQUIRE(r.global.evaluations <= 60);
  REQUIRE(r.local_evaluations() <= 101);
  REQUIRE(static_cast<int>(seen.size()) == r.evaluations());
  for (std::size_t i = 0; i < seen.size(); ++i) {
    REQUIRE(seen[i].index == static_cast<int>(i) + 1);
    const std::string expected = static_cast<int>(i) < r.global.evaluations ? "global"
                                 : static_cast<int>(i) < r.global.evaluations + r.local[0].evaluations ? "polish-1"
                                                                                                      : "polish-2";
    REQUIRE(seen[i].phase == expected);
  }
  REQUIRE(r.best_value <= r.global.best_value);
  REQUIRE(r.best_value < 1e-10);
  REQUIRE(r.best_phase != "global");
  PolishOptions bad;
  bad.algorithm = "direct-l";
  bad.evaluations = 10;
  REQUIRE_THROWS_AS(bad.validate(), InputError);
}
