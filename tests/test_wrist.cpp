// The planar-wrist arm (docs/wrist.md): the model (DOF, joint names, hand
// from de Leva's table scaled to table 3.1, reach, default target), its gains
// and movement spaces, the held posture, and the locked-wrist limit's trend.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include "apps/studies/wrist_study.hpp"
#include "core/presets.hpp"
#include "dynamics/kinematics.hpp"
#include "optimize/thesis_data.hpp"
#include "optimize/whip_task.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;

namespace {

Model wrist_model(const ArmSpec& arm = ArmSpec{}) { return build_model(preset("fitted").whip, ArmKind::planar_wrist, arm); }

nlohmann::json anthropometry() {
  std::ifstream in(std::string(WHIP_TEST_DATA_DIR) + "/../../data/anthropometry/de_leva_1996_hand.json");
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}

}  // namespace

TEST_CASE("the planar-wrist arm has three planar joints and a hand", "[wrist]") {
  const Model m = wrist_model();
  const ArmSpec a;
  REQUIRE(m.summary.arm_dof == 3);
  REQUIRE(m.nv == 3 + 25);
  REQUIRE(m.planar);
  REQUIRE(m.joint_names[0] == "shoulder");
  REQUIRE(m.joint_names[1] == "elbow");
  REQUIRE(m.joint_names[2] == "wrist");
  REQUIRE(m.joint_names[3] == "node 1");
  REQUIRE(m.summary.first_whip_joint == 3);
  REQUIRE(m.summary.arm_bodies == std::vector<int>{0, 1, 2});
  REQUIRE(m.parent[3] == 2);                                          // the handle hangs from the hand
  REQUIRE((m.joint_origin[2] - Vec3(0, 0, -0.291)).norm() == 0.0);    // the wrist at the forearm's end
  REQUIRE((m.joint_origin[3] - Vec3(0, 0, -a.hand_length)).norm() == 0.0);
  REQUIRE(m.stiffness[3] == 0.0);                                     // the handle is free
  REQUIRE(m.summary.arm_mass == Approx(1.595 + 0.869 + a.hand_mass).epsilon(1e-15));
  // Reach: L1 + L2 + hand + whip; the target 0.01 m beyond it.
  const double reach = 0.294 + 0.291 + a.hand_length + 25 * test::fitted_node().l;
  REQUIRE(full_reach(m) == Approx(reach).epsilon(1e-15));
  REQUIRE((default_target(m, TaskKind::planar) - Vec3(reach + 0.01, 0, 0)).norm() < 1e-15);
  // Straight arm: the tip at the full reach, straight down.
  REQUIRE((point_position(m, Eigen::VectorXd::Zero(m.nv), m.tip_body, m.tip_offset) - Vec3(0, 0, -reach)).norm() < 1e-14);
}

TEST_CASE("the hand is de Leva's scaled to table 3.1, as data/anthropometry says", "[wrist]") {
  const nlohmann::json j = anthropometry();
  const nlohmann::json& d = j.at("de_leva");
  const HandAnthropometry h;
  REQUIRE(d.at("hand").at("mass_fraction").get<double>() == h.mass_fraction);
  REQUIRE(d.at("hand").at("length_m").get<double>() == h.length);
  REQUIRE(d.at("hand").at("com_fraction").get<double>() == h.com_fraction);
  REQUIRE(d.at("hand").at("r_sagittal").get<double>() == h.r_sagittal);
  REQUIRE(d.at("hand").at("r_transverse").get<double>() == h.r_transverse);
  REQUIRE(d.at("hand").at("r_longitudinal").get<double>() == h.r_longitudinal);
  REQUIRE(d.at("upper_arm").at("mass_fraction").get<double>() == h.upper_arm_mass_fraction);
  REQUIRE(d.at("forearm").at("mass_fraction").get<double>() == h.forearm_mass_fraction);
  REQUIRE(d.at("forearm").at("length_m").get<double>() == h.forearm_length);
  const ArmSpec a;
  const nlohmann::json& hand = j.at("hand");
  CHECK(a.hand_mass == Approx(hand.at("mass_kg").get<double>()).epsilon(1e-14));
  CHECK(a.hand_length == Approx(hand.at("length_m").get<double>()).epsilon(1e-14));
  CHECK(a.hand_com == Approx(hand.at("com_m").get<double>()).epsilon(1e-14));
  CHECK(a.hand_inertia.x() == Approx(hand.at("inertia_com_kg_m2").at("Ixx").get<double>()).epsilon(1e-14));
  CHECK(a.hand_inertia.y() == Approx(hand.at("inertia_com_kg_m2").at("Iyy").get<double>()).epsilon(1e-14));
  CHECK(a.hand_inertia.z() == Approx(hand.at("inertia_com_kg_m2").at("Izz").get<double>()).epsilon(1e-14));
  // By hand: M = 2.464 / 0.0433 kg, s = 0.291 / 0.2689.
  const double M = 2.464 / 0.0433, s = 0.291 / 0.2689;
  CHECK(a.hand_mass == Approx(0.0061 * M).epsilon(1e-14));
  CHECK(a.hand_length == Approx(0.0862 * s).epsilon(1e-14));
  CHECK(a.hand_inertia.y() == Approx(a.hand_mass * std::pow(0.513 * a.hand_length, 2)).epsilon(1e-14));
}

TEST_CASE("the wrist's gains, parameters and movement spaces", "[wrist]") {
  const ImpedanceGains g = task_gains(TaskKind::planar, 3);
  REQUIRE(g.K.rows() == 3);
  CHECK(g.K.topLeftCorner(2, 2) == ImpedanceGains::planar().K);
  CHECK(g.K(2, 2) == wrist_stiffness);
  CHECK(g.K(0, 2) == 0.0);
  CHECK(g.K(2, 1) == 0.0);
  CHECK(g.B.isApprox(0.1 * g.K, 1e-15));
  CHECK(task_parameter_count(TaskKind::planar, 3) == 7);
  CHECK(task_parameter_names(TaskKind::planar, 3) ==
        std::vector<std::string>{"phi_1i", "phi_2i", "phi_3i", "phi_1f", "phi_2f", "phi_3f", "D"});
  Eigen::VectorXd lo, hi;
  task_bounds(TaskKind::planar, lo, hi, 3);
  const MovementSpace single = movement_space(TaskKind::planar, MovementFamily::single, 3);
  CHECK(single.names == task_parameter_names(TaskKind::planar, 3));
  CHECK(single.lower == lo);
  CHECK(single.upper == hi);
  CHECK(single.arm_dof() == 3);
  CHECK(movement_space(TaskKind::planar, MovementFamily::two, 3).size() == 12);
  CHECK(movement_space(TaskKind::planar, MovementFamily::oscillation, 3).size() == 12);
  CHECK_THROWS_AS(movement_space(TaskKind::spatial, MovementFamily::single, 3), InputError);
  const Model m = wrist_model();
  const WhipTask task(m, TaskKind::planar, make_task_options(m, TaskKind::planar));
  CHECK(task.parameter_count() == 7);
  CHECK(task.options().gains.K == g.K);
  // The 2-joint planar arm is refused by nothing it used to accept.
  const Model two = build_model(preset("fitted").whip, ArmKind::planar);
  CHECK(WhipTask(two, TaskKind::planar, make_task_options(two, TaskKind::planar)).parameter_count() == 5);
}

TEST_CASE("gravity compensation holds the wrist arm still in a held posture", "[wrist]") {
  const Model m = wrist_model();
  const WhipTask task(m, TaskKind::planar, make_task_options(m, TaskKind::planar));
  const double a = -0.9, b = 1.1, c = 0.4;
  Eigen::VectorXd p(7);
  p << a, b, c, a, b, c, 0.8;
  double worst = 0.0;
  const TaskEvaluation e = task.evaluate(p, [&](const TaskSample& s) {
    if (s.t <= 1.0) worst = std::max({worst, std::abs(s.q[0] - a), std::abs(s.q[1] - b), std::abs(s.q[2] - c)});
  });
  REQUIRE(e.ok);
  REQUIRE(worst < 1e-9);
  const ArmSpec arm;
  const Vec3 hand(0.294 * std::sin(a) + 0.291 * std::sin(a + b) + arm.hand_length * std::sin(a + b + c), 0.0,
                  -0.294 * std::cos(a) - 0.291 * std::cos(a + b) - arm.hand_length * std::cos(a + b + c));
  const Vec3 tip = hand + Vec3(0.0, 0.0, -25 * test::fitted_node().l);
  REQUIRE(e.L_star == Approx((tip - default_target(m, TaskKind::planar)).norm()).epsilon(1e-9));
}

TEST_CASE("a straight wrist of no length, mass or inertia is singular, and reported", "[wrist]") {
  ArmSpec arm;
  arm.hand_mass = arm.hand_length = arm.hand_com = 0.0;
  arm.hand_inertia = Vec3::Zero();
  const Model m = wrist_model(arm);
  const WhipTask task(m, TaskKind::planar, make_task_options(m, TaskKind::planar));
  const TaskEvaluation e = task.evaluate(with_wrist(thesis_optimum("planar", "fitted", 1).params_vector()));
  REQUIRE_FALSE(e.ok);
  REQUIRE(e.L_star == failed_evaluation_penalty);
}

TEST_CASE("welded_hand of a zero hand is table 3.1's arm", "[wrist]") {
  ArmSpec arm;
  arm.hand_mass = arm.hand_length = arm.hand_com = 0.0;
  arm.hand_inertia = Vec3::Zero();
  const ArmSpec w = studies::welded_hand(arm);
  const ArmSpec thesis;
  CHECK(w.fore_mass == thesis.fore_mass);
  CHECK(w.fore_length == thesis.fore_length);
  CHECK(w.fore_com == thesis.fore_com);
  CHECK(w.fore_inertia == thesis.fore_inertia);
}

TEST_CASE("the locked-wrist limit: L* tends to the welded-hand 2-joint arm's as k_w rises", "[wrist]") {
  // The thesis's fitted optimum (table 7.3), the wrist straight; k_w within the
  // step's bound (docs/wrist.md: 188 N m/rad at h = 1e-4).
  studies::TaskSetupOptions base;
  const Eigen::VectorXd p = thesis_optimum("planar", "fitted", 1).params_vector();
  const studies::LockedWrist r = studies::locked_wrist(base, "fitted", ArmSpec{}, {1.21, 12.1, 121}, p);
  REQUIRE(r.rows.size() == 3);
  double last = 1e9;
  for (const auto& row : r.rows) {
    REQUIRE(row.ok);
    const double gap = std::abs(row.L_star - r.L_star_welded);
    CHECK(gap < last / 5);  // about 1/k: 2.8e-2, 2.5e-3, 2.1e-4 m
    last = gap;
  }
  CHECK(last < 1e-3);
  CHECK(r.rows.back().max_wrist_angle < 0.01);
}

TEST_CASE("a hand of zero length and mass: the 2-joint arm's L* (0.015216) in the limits", "[wrist]") {
  // The hand keeps its rotational inertia (with none the wrist is singular). A
  // free wrist (k_w = 0) then spins a massless flywheel on the free handle's
  // point, which moves nothing: exactly the 2-joint arm. A stiff wrist welds
  // the flywheel to the forearm: the welded arm, which differs by that inertia.
  studies::TaskSetupOptions base;
  const Eigen::VectorXd p = thesis_optimum("planar", "fitted", 1).params_vector();
  ArmSpec arm;
  arm.hand_mass = arm.hand_length = arm.hand_com = 0.0;
  const Model two = build_model(preset("fitted").whip, ArmKind::planar);
  const double L2 = WhipTask(two, TaskKind::planar, make_task_options(two, TaskKind::planar)).evaluate(p).L_star;
  CHECK(L2 == Approx(0.015216).margin(5e-7));
  const studies::LockedWrist r = studies::locked_wrist(base, "fitted", arm, {0.0, 1.21, 12.1, 121}, p);
  CHECK(std::abs(r.rows[0].L_star - L2) < 1e-9);
  for (std::size_t k = 2; k < r.rows.size(); ++k)
    CHECK(std::abs(r.rows[k].L_star - r.L_star_welded) < std::abs(r.rows[k - 1].L_star - r.L_star_welded));
  CHECK(std::abs(r.L_star_welded - L2) < 1e-4);  // the hand's 0.00079 kg m^2 on the forearm
}

TEST_CASE("the wrist arm's families: two with Delta2 = 0 and oscillation with A = 0 are single", "[wrist]") {
  const Model m = build_model(preset("short").whip, ArmKind::planar_wrist);
  Eigen::VectorXd single(7), two(12), osc(12);
  single << -1.4, 1.3, 0.0, 1.4, 0.1, -0.6, 0.6;
  two << -1.4, 1.3, 0.0, 1.4, 0.1, -0.6, 1.4, 0.1, -0.6, 0.6, 0.5, 0.3;
  osc << -1.4, 1.3, 0.0, 1.4, 0.1, -0.6, 0.6, 0.0, 0.0, 0.0, 2.0, 0.0;
  double L[3];
  int i = 0;
  for (const MovementFamily f : {MovementFamily::single, MovementFamily::two, MovementFamily::oscillation}) {
    TaskOptions o = make_task_options(m, TaskKind::planar);
    o.movement = f;
    const WhipTask task(m, TaskKind::planar, o);
    const TaskEvaluation e = task.evaluate(i == 0 ? single : i == 1 ? two : osc);
    REQUIRE(e.ok);
    L[i++] = e.L_star;
  }
  CHECK(L[1] == L[0]);
  CHECK(L[2] == L[0]);
}
