// The spatial whip task (thesis ch. 8): the sagittal-plane restriction against
// the planar task, the arm held still by gravity compensation, the straight-down
// handle solve and its singular pose, the zero-radius run past the handle
// singularity, and table 8.2's optima.
#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "core/constants.hpp"
#include "control/impedance.hpp"
#include "core/error.hpp"
#include "core/presets.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/rnea.hpp"
#include "optimize/landscape.hpp"
#include "optimize/thesis_data.hpp"
#include "optimize/whip_task.hpp"
#include "numeric_helpers.hpp"

using namespace whip;

namespace {


Model fitted(ArmKind arm, double radius) {
  WhipSpec w = preset("fitted").whip;
  w.spatial = arm == ArmKind::spatial;
  w.node_radius = radius;
  return build_model(w, arm);
}

TaskOptions options(const Model& model, TaskKind kind, ImpedanceGains gains, double duration, int target = 1) {
  TaskOptions o;
  o.gains = std::move(gains);
  o.duration = duration;
  o.target = default_target(model, kind, target);
  return o;
}

// Eq. 7.2's K on J1 and the elbow (J4); J2 and J3 uncoupled, with eq. 8.2's
// diagonal stiffness; B = 0.1 K as in the planar task.
ImpedanceGains planar_gains_on_spatial_arm() {
  const ImpedanceGains p = ImpedanceGains::planar(), s = ImpedanceGains::spatial();
  ImpedanceGains g;
  g.K = Eigen::MatrixXd::Zero(4, 4);
  g.K(0, 0) = p.K(0, 0);
  g.K(0, 3) = p.K(0, 1);
  g.K(3, 0) = p.K(1, 0);
  g.K(3, 3) = p.K(1, 1);
  g.K(1, 1) = s.K(1, 1);
  g.K(2, 2) = s.K(2, 2);
  g.B = 0.1 * g.K;
  return g;
}

Eigen::VectorXd random_phi_i(std::mt19937& rng) {
  Eigen::VectorXd lo, hi;
  task_bounds(TaskKind::spatial, lo, hi);
  Eigen::VectorXd phi(4);
  for (int j = 0; j < 4; ++j) phi[j] = std::uniform_real_distribution<double>(lo[j], hi[j])(rng);
  return phi;
}

}  // namespace

TEST_CASE("spatial targets: (R, 0, 0), (R, 45 deg, 0), (R, 45 deg, 45 deg) with R = 2.395 m", "[task][spatial]") {
  const Model model = fitted(ArmKind::spatial, 0.012);
  const double R = 0.294 + 0.291 + 1.8 + 0.01, c = std::sqrt(0.5);
  REQUIRE((default_target(model, TaskKind::spatial, 1) - Vec3(R, 0, 0)).norm() < 1e-15);
  REQUIRE((default_target(model, TaskKind::spatial, 2) - Vec3(R * c, R * c, 0)).norm() < 1e-15);
  REQUIRE((default_target(model, TaskKind::spatial, 3) - Vec3(R * 0.5, R * 0.5, R * c)).norm() < 1e-15);
  REQUIRE_THROWS_AS(default_target(model, TaskKind::spatial, 7), InputError);  // 4-6 are the authors' (test_authors_targets)
  REQUIRE(model.nv == 54);
}

TEST_CASE("the spatial task restricted to the sagittal plane reproduces the planar task", "[task][spatial]") {
  // Same parameters (table 7.3's fitted optimum, phi_2 = phi_3 = 0), the same
  // controller and node radius. Planar shoulder = J1, planar elbow = J4, planar
  // node i = spatial node i's y hinge (x hinge 0). Both runs are the same
  // semi-implicit Euler map of the same ODE; they differ only by the round-off
  // of two ABA implementations (planar fast path vs. spatial): 2e-15 measured,
  // 0 out of the plane. 1e-9 leaves room for another summation order, whose
  // round-off the ill-conditioned chain (cond(M) ~ 1e6 and up) amplifies.
  const double a1 = -1.367, a2 = 0.015, b1 = 1.571, b2 = 0.054, D = 0.810;
  Eigen::VectorXd planar_params(5), spatial_params(9);
  planar_params << a1, a2, b1, b2, D;
  spatial_params << a1, 0.0, 0.0, a2, b1, 0.0, 0.0, b2, D;
  for (double radius : {0.0, 0.012}) {
    const Model pm = fitted(ArmKind::planar, radius), sm = fitted(ArmKind::spatial, radius);
    const WhipTask planar(pm, TaskKind::planar, options(pm, TaskKind::planar, ImpedanceGains::planar(), 1.0));
    const WhipTask spatial(sm, TaskKind::spatial, options(sm, TaskKind::spatial, planar_gains_on_spatial_arm(), 1.0));
    std::vector<Eigen::VectorXd> reference;
    const TaskEvaluation ep = planar.evaluate(planar_params, [&](const TaskSample& s) { reference.push_back(s.q); });
    REQUIRE(ep.ok);
    double worst = 0.0, worst_out_of_plane = 0.0;
    std::size_t k = 0;
    const TaskEvaluation es = spatial.evaluate(spatial_params, [&](const TaskSample& s) {
      const Eigen::VectorXd& p = reference.at(k++);
      worst = std::max({worst, std::abs(s.q[0] - p[0]), std::abs(s.q[3] - p[1])});
      worst_out_of_plane = std::max({worst_out_of_plane, std::abs(s.q[1]), std::abs(s.q[2])});
      for (int i = 0; i < 25; ++i) {
        worst = std::max(worst, std::abs(s.q[4 + 2 * i + 1] - p[2 + i]));
        worst_out_of_plane = std::max(worst_out_of_plane, std::abs(s.q[4 + 2 * i]));
      }
    });
    CAPTURE(radius, worst, worst_out_of_plane, ep.L_star, es.L_star);
    REQUIRE(es.ok);
    REQUIRE(k == reference.size());
    REQUIRE(k == 10001);
    REQUIRE(worst < 1e-9);
    REQUIRE(worst_out_of_plane < 1e-9);
    REQUIRE(es.L_star == Approx(ep.L_star).margin(1e-9));
    REQUIRE(es.t_star == ep.t_star);
  }
}

TEST_CASE("eq. 8.2's K couples J1 to J2 and J3: the same movement leaves the sagittal plane", "[task][spatial]") {
  const Model sm = fitted(ArmKind::spatial, 0.012);
  const WhipTask spatial(sm, TaskKind::spatial, options(sm, TaskKind::spatial, ImpedanceGains::spatial(), 1.0));
  Eigen::VectorXd p(9);
  p << -1.367, 0.0, 0.0, 0.015, 1.571, 0.0, 0.0, 0.054, 0.810;
  double out_of_plane = 0.0;
  REQUIRE(spatial.evaluate(p, [&](const TaskSample& s) {
                   out_of_plane = std::max({out_of_plane, std::abs(s.q[1]), std::abs(s.q[2])});
                 }).ok);
  // K(2, 1) = 9.0 and K(3, 1) = -13.6 N m/rad against a J1 error of ~1 rad.
  REQUIRE(out_of_plane > 1e-2);
}

TEST_CASE("gravity compensation holds the spatial arm and the hanging whip still", "[task][spatial][control]") {
  // phi_i = phi_f at random postures: with the whip straight down, tau_G is the
  // exact static torque (eq. 7.3 with 3 x 4 Jacobians) and the springs are at
  // rest, so qdd = 0 up to ABA round-off (measured <= 7e-14; drift 1e-17).
  const Model model = fitted(ArmKind::spatial, 0.012);
  const WhipTask task(model, TaskKind::spatial, options(model, TaskKind::spatial, ImpedanceGains::spatial(), 1.0));
  Data data(model);
  GravityCompensation gc(model);
  std::mt19937 rng(8);
  for (int trial = 0; trial < 4; ++trial) {
    const Eigen::VectorXd phi = random_phi_i(rng);
    Eigen::VectorXd q0, tau = Eigen::VectorXd::Zero(model.nv), tau_g(4);
    task.initial_state(phi, q0);
    gc.compute(model, data, q0, tau_g);
    tau.head(4) = tau_g;
    REQUIRE(aba(model, data, q0, Eigen::VectorXd::Zero(model.nv), tau) == Status::ok);
    const double qdd = data.qdd.cwiseAbs().maxCoeff();
    Eigen::VectorXd p(9);
    p << phi, phi, 0.7;
    double drift = 0.0;
    const TaskEvaluation e = task.evaluate(p, [&](const TaskSample& s) {
      drift = std::max(drift, (s.q - q0).cwiseAbs().maxCoeff());
    });
    CAPTURE(trial, phi.transpose(), qdd, drift);
    REQUIRE(e.ok);
    REQUIRE(qdd < 1e-11);
    REQUIRE(drift < 1e-9);
  }
}

TEST_CASE("the straight-down handle solve puts every node below the hand", "[task][spatial]") {
  // Random phi_i in table 8.1's box: the tip's (x, y) is the hand's to 1e-12
  // (a few rounding errors of unit rotations times the 2.385 m reach; 4e-16
  // measured), the
  // whip hangs its full length, and beta lies in (-pi/2, pi/2).
  const Model model = fitted(ArmKind::spatial, 0.012);
  const WhipTask task(model, TaskKind::spatial, options(model, TaskKind::spatial, ImpedanceGains::spatial(), 3.0));
  Data data(model);
  const int handle = model.summary.first_whip_joint, fore = model.summary.arm_bodies[1];
  std::mt19937 rng(21);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd phi = random_phi_i(rng);
    Eigen::VectorXd q0;
    task.initial_state(phi, q0);
    REQUIRE(q0.head(4) == phi);
    REQUIRE(q0.tail(model.nv - handle - 2).cwiseAbs().maxCoeff() == 0.0);
    forward_kinematics(model, data, q0);
    const Vec3 hand = body_point(data, fore, model.summary.hand_offset);
    const Vec3 tip = tip_position(model, data);
    CAPTURE(trial, phi.transpose(), (tip - hand).transpose());
    REQUIRE(std::abs(tip.x() - hand.x()) < 1e-12);
    REQUIRE(std::abs(tip.y() - hand.y()) < 1e-12);
    REQUIRE(tip.z() == Approx(hand.z() - 1.8).margin(1e-12));
    REQUIRE(std::abs(q0[handle + 1]) < pi / 2);
  }
}

TEST_CASE("a posture that puts the straight-down handle at beta = +-pi/2 is reported", "[task][spatial][singularity]") {
  // J1 + J4 = -+pi/2 about (0, -1, 0), J2 = J3 = 0: the hand's x axis (the
  // handle's first hinge) is vertical, so no alpha, beta with |beta| < pi/2 hangs it.
  const Model model = fitted(ArmKind::spatial, 0.012);
  const WhipTask task(model, TaskKind::spatial, options(model, TaskKind::spatial, ImpedanceGains::spatial(), 3.0));
  for (double sign : {1.0, -1.0}) {
    Eigen::VectorXd phi(4), q0;
    phi << -0.4, 0.0, 0.0, 0.4 - sign * pi / 2;
    std::string why;
    CAPTURE(sign);
    REQUIRE_FALSE(task.try_initial_state(phi, q0, why));
    REQUIRE_THAT(why, Catch::Contains("two-hinge singularity") &&
                          Catch::Contains(sign > 0 ? "beta = +1.570796" : "beta = -1.570796"));
    REQUIRE_THROWS_AS(task.initial_state(phi, q0), InputError);
    Eigen::VectorXd p(9);
    p << phi, phi, 0.8;
    const TaskEvaluation e = task.evaluate(p);
    REQUIRE_FALSE(e.ok);
    REQUIRE(e.L_star == failed_evaluation_penalty);
    REQUIRE(e.message == why);
    // A micro-radian away the solve succeeds, with beta next to the pole.
    phi[3] += 1e-6 * sign;
    REQUIRE(task.try_initial_state(phi, q0, why));
    REQUIRE(std::abs(q0[model.summary.first_whip_joint + 1]) == Approx(pi / 2 - 1e-6).margin(1e-9));
  }
}

TEST_CASE("with r = 0 the target-1 optimum passes the handle singularity accurately", "[task][spatial][singularity][slow]") {
  // Table 8.2's T1 movement brings node 1's y hinge (beta) to within ~2e-4 rad
  // of pi/2 at t ~ 1.61 s (1.7e-4 at 1.6095 s measured), where with point masses the x hinge's articulated
  // inertia nearly vanishes. The run completes accurately (a singularity
  // report, exit 3, would now fail this test).
  const Model point = fitted(ArmKind::spatial, 0.0), sphere = fitted(ArmKind::spatial, 0.012);
  const ThesisOptimum t1 = thesis_spatial_optimum(1);
  const WhipTask task(point, TaskKind::spatial, options(point, TaskKind::spatial, ImpedanceGains::spatial(), 3.0));
  const WhipTask ref(sphere, TaskKind::spatial, options(sphere, TaskKind::spatial, ImpedanceGains::spatial(), 3.0));
  const int beta = point.summary.first_whip_joint + 1;
  double closest = 1.0, t_closest = 0.0;
  Eigen::VectorXd q_c, qd_c, tau_c;
  std::vector<Vec3> tips;
  const TaskEvaluation e = task.evaluate(t1.params_vector(), [&](const TaskSample& s) {
    tips.push_back(point_position(point, s.q, point.tip_body, point.tip_offset));
    const double gap = std::abs(std::cos(s.q[beta]));  // ~ the angle to the nearest beta = pi/2 + n pi
    if (gap < closest) {
      closest = gap;
      t_closest = s.t;
      q_c = s.q;
      qd_c = s.qd;
      tau_c = s.tau;
    }
  }, 1);
  CAPTURE(closest, t_closest, e.ok, e.message, e.L_star);
  REQUIRE(closest < 5e-4);
  REQUIRE(std::abs(t_closest - 1.61) < 0.05);
  // Today's behaviour (issue 23): the run completes, L* = 0.049868 (regression
  // lock of this program's output; the independent evidence is (1) and (2)).
  REQUIRE(e.ok);
  REQUIRE(std::abs(e.L_star - 0.04987) < 5e-5);
  // (1) at the closest state ABA agrees with the CRBA solve to the
  // backward-stability bound 10 n eps cond(M) (as tests/test_singularity.cpp;
  // cond 1.3e12 there, relative error 1.2e-5 against a bound of 0.16);
  Data data(point);
  REQUIRE(aba(point, data, q_c, qd_c, tau_c) == Status::ok);
  const Eigen::VectorXd qdd = data.qdd;
  const Eigen::MatrixXd M = crba(point, data, q_c);
  const Eigen::VectorXd qdd_ref = M.ldlt().solve(tau_c - bias_torques(point, data, q_c, qd_c));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M, Eigen::EigenvaluesOnly);
  const double cond = es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
  const double err = (qdd - qdd_ref).cwiseAbs().maxCoeff() / std::max(1.0, qdd_ref.cwiseAbs().maxCoeff());
  CAPTURE(cond, err);
  REQUIRE(err <= 10.0 * point.nv * kEps * cond);
  // (2) the tip path stays next to the r = 0.012 run's (the spheres add ~1 %
  // to each node's inertia about its joint, a mm-scale change of the path):
  // a blow-up at the singularity would throw the tip metres away (10 mm
  // measured; L* 0.049868 against 0.049918).
  std::size_t k = 0;
  double worst = 0.0;
  const TaskEvaluation er = ref.evaluate(t1.params_vector(), [&](const TaskSample& s) {
    worst = std::max(worst, (point_position(sphere, s.q, sphere.tip_body, sphere.tip_offset) - tips.at(k++)).norm());
  });
  CAPTURE(worst, er.L_star);
  REQUIRE(er.ok);
  REQUIRE(worst < 0.05);
  REQUIRE(std::abs(e.L_star - er.L_star) < 0.002);
}

TEST_CASE("table 8.2's optima evaluated: T1 reproduces, T2 and T3 as MuJoCo 2.2.2 gives them", "[task][spatial][slow]") {
  // T1 (thesis 0.050384) reproduces within 0.002 m, the planar task's
  // tolerance. T2 and T3 (thesis 0.069136, 0.162527) do not reproduce, also
  // not in MuJoCo 2.2.2 on the authors' own models (about 0.102 and 0.136): we
  // check against those independent values within 0.002 m.
  const Model model = fitted(ArmKind::spatial, 0.012);
  const double expected[] = {0.0, 0.0499, 0.102, 0.136};
  for (int target : {1, 2, 3}) {
    const WhipTask task(model, TaskKind::spatial, options(model, TaskKind::spatial, ImpedanceGains::spatial(), 3.0, target));
    const ThesisOptimum o = thesis_spatial_optimum(target);
    const TaskEvaluation e = task.evaluate(o.params_vector());
    CAPTURE(target, e.L_star, e.t_star, o.L_star);
    REQUIRE(e.ok);
    REQUIRE(std::abs(e.L_star - expected[target]) <= 0.002);
  }
  REQUIRE(thesis_spatial_optimum(1).L_star == 0.050384);
  REQUIRE_THROWS_AS(thesis_spatial_optimum(4), InputError);
}

TEST_CASE("a landscape slice through table 8.2's T1 optimum", "[task][spatial][landscape]") {
  // phi_1f (index 4) by D (index 8), +-0.1 in steps of 0.05: 5 x 5 points, the
  // centre on the grid (to the rounding of c - 0.1 + 2 * 0.05), the others held.
  const Eigen::VectorXd c = thesis_spatial_optimum(1).params_vector();
  Eigen::VectorXd lo, hi;
  task_bounds(TaskKind::spatial, lo, hi);
  const LandscapeGrid g = make_slice_grid(c, 4, 8, 0.1, 0.05, lo, hi);
  REQUIRE(g.a.size() == 5);
  REQUIRE(g.b.size() == 5);
  REQUIRE(g.a.front() == Approx(c[4] - 0.1).epsilon(1e-15));
  REQUIRE(g.b.back() == Approx(c[8] + 0.1).epsilon(1e-15));
  REQUIRE((g.point(2 * 5 + 2) - c).cwiseAbs().maxCoeff() < 1e-15);
  const Eigen::VectorXd corner = g.point(24);
  for (int i : {0, 1, 2, 3, 5, 6, 7}) REQUIRE(corner[i] == c[i]);
  // Clipped to table 8.1: phi_2i = 0 +- 2 covers [-pi/2, pi/2] only, D = 0.95 +- 2 [0.4, 1.5].
  const LandscapeGrid wide = make_slice_grid(c, 1, 8, 2.0, 0.5, lo, hi);
  REQUIRE(wide.a.front() == -pi / 2);
  REQUIRE(wide.a.back() <= pi / 2);
  REQUIRE(wide.a.size() == 7);  // -pi/2 + 0.5 k, k = 0 .. 6
  REQUIRE(wide.b.front() == 0.4);  // D in [0.4, 1.5]: 0.4, 0.9, 1.4
  REQUIRE(wide.b.size() == 3);
  REQUIRE_THROWS_AS(make_slice_grid(c, 4, 4, 0.1, 0.05, lo, hi), InputError);
  REQUIRE_THROWS_AS(make_slice_grid(c, 4, 8, 0.0, 0.05, lo, hi), InputError);
  Eigen::VectorXd outside = c;
  outside[8] = 3.0;  // D beyond 1.5 + 0.1
  REQUIRE_THROWS_AS(make_slice_grid(outside, 4, 8, 0.1, 0.05, lo, hi), InputError);
}
