// The ball shoulder (issue 37): the ball joint reproduces J1-J3's physics at
// equivalent states (positions, energies, accelerations, gravity
// compensation), eq. 8.1 on SO(3) equals eq. 8.1 to O(delta^2) about its
// reference posture, the SO(3) minimum-jerk trajectory, and a movement through
// the angle shoulder's gimbal.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "control/ball_shoulder.hpp"
#include "control/gravity_compensation.hpp"
#include "core/ball_joint.hpp"
#include "core/constants.hpp"
#include "core/presets.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/kinematics.hpp"
#include "optimize/shoulder_posture.hpp"
#include "optimize/whip_task.hpp"
#include "arm_helpers.hpp"

using namespace whip;

namespace {

using test::spatial_arm;  // tests/arm_helpers.hpp

// Shoulder angles at least `margin` from the gimbal theta_2 = +-pi/2.
Eigen::Vector4d random_posture(std::mt19937_64& rng, double margin) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  return Eigen::Vector4d(pi * u(rng), (pi / 2 - margin) * u(rng), pi * u(rng), 1.2 + u(rng));
}

// The ball model's state equivalent to the angle model's (q, qd): the ball's Q
// = R(J1, J2, J3), its body rates E(theta) thetad, everything else the same.
void to_ball(const Model& ball, const Eigen::VectorXd& q, const Eigen::VectorXd& qd, Eigen::VectorXd& qb,
             Eigen::VectorXd& qdb) {
  qb = neutral_configuration(ball);
  set_arm_posture(ball, q.head(4), qb);
  qb.tail(ball.nq - 5) = q.tail(q.size() - 4);
  qdb = qd;
  qdb.head<3>() = shoulder_rate_jacobian(q.head<3>()) * qd.head<3>();
}

}  // namespace

TEST_CASE("the ball joint: quaternion maps and its model's layout", "[ball]") {
  std::mt19937_64 rng(37);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Vec3 w = 3.0 * Vec3(u(rng), u(rng), u(rng)).normalized() * std::abs(u(rng));
    const Mat3 R = rotation_exp(w);
    const Vec4 Q = rotation_quaternion(R);
    REQUIRE((quaternion_rotation(Q.data()) - R).norm() < 1e-14);
    REQUIRE((rotation_log(R) - w).norm() < 1e-12);  // |w| < pi
  }
  const Model m = spatial_arm(Shoulder::ball, 3);
  REQUIRE(m.summary.ball_shoulder);
  REQUIRE(m.ball_joints == 1);
  REQUIRE(m.summary.arm_dof == 4);
  REQUIRE(m.nq == m.nv + 1);
  REQUIRE(m.joint[3].iq == 4);  // the elbow after the ball's 4 numbers
  REQUIRE(m.joint_names[0] == "shoulder x");
  REQUIRE(configuration_names(m)[0] == "ball1_w");
  REQUIRE_THROWS_WITH(build_model(preset("fitted").whip, ArmKind::planar, [] {
                        ArmSpec a;
                        a.shoulder = Shoulder::ball;
                        return a;
                      }()),
                      Catch::Contains("expected arm = spatial"));
}

TEST_CASE("the ball shoulder moves as J1-J3 at equivalent states", "[ball]") {
  const Model angles = spatial_arm(Shoulder::angles, 4), ball = spatial_arm(Shoulder::ball, 4);
  Data da(angles), db(ball);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(angles.nq), qd(angles.nv), tau = Eigen::VectorXd::Zero(angles.nv);
    q.head(4) = random_posture(rng, 0.3);
    for (int i = 4; i < angles.nv; ++i) q[i] = 0.8 * u(rng);
    for (int i = 0; i < angles.nv; ++i) qd[i] = 2.0 * u(rng);
    for (int i = 0; i < 4; ++i) tau[i] = 5.0 * u(rng);
    Eigen::VectorXd qb, qdb;
    to_ball(ball, q, qd, qb, qdb);
    const Mat3 E = shoulder_rate_jacobian(q.head<3>());
    Eigen::VectorXd taub = tau;
    taub.head<3>() = E.transpose().inverse() * tau.head<3>();  // the same power: w . tau_b = thetad . tau
    forward_kinematics(angles, da, q);
    forward_kinematics(ball, db, qb);
    REQUIRE((tip_position(angles, da) - tip_position(ball, db)).norm() < 1e-13);
    const Energy ea = energy(angles, da, q, qd), eb = energy(ball, db, qb, qdb);
    REQUIRE(std::abs(ea.kinetic - eb.kinetic) <= 1e-12 * (1.0 + ea.kinetic));
    REQUIRE(std::abs(ea.gravity - eb.gravity) <= 1e-12 * (1.0 + std::abs(ea.gravity)));
    REQUIRE(aba(angles, da, q, qd, tau) == Status::ok);
    REQUIRE(aba(ball, db, qb, qdb, taub) == Status::ok);
    // w' = E thetadd + (dE/dt) thetad, dE/dt by central differences along thetad.
    const double h = 1e-6;
    const Vec3 th = q.head<3>(), thd = qd.head<3>();
    const Mat3 Ed = (shoulder_rate_jacobian(th + h * thd) - shoulder_rate_jacobian(th - h * thd)) / (2.0 * h);
    Eigen::VectorXd expected = da.qdd;
    expected.head<3>() = E * da.qdd.head<3>() + Ed * thd;
    CAPTURE(trial, (db.qdd - expected).cwiseAbs().maxCoeff());
    REQUIRE((db.qdd - expected).cwiseAbs().maxCoeff() <= 1e-7 * (1.0 + expected.cwiseAbs().maxCoeff()));
    // Gravity compensation through the same Jacobians: tau_G,ball = E^-T tau_G,angles.
    Eigen::VectorXd ga(4), gb(4);
    GravityCompensation(angles).compute(angles, da, q, ga);
    GravityCompensation(ball).compute(ball, db, qb, gb);
    Eigen::VectorXd gexp = ga;
    gexp.head<3>() = E.transpose().inverse() * ga.head<3>();
    REQUIRE((gb - gexp).cwiseAbs().maxCoeff() <= 1e-10 * (1.0 + ga.cwiseAbs().maxCoeff()));
  }
}

TEST_CASE("eq. 8.1 on SO(3) equals eq. 8.1 to O(delta^2) about its reference posture", "[ball][impedance]") {
  const ImpedanceGains gains = ImpedanceGains::spatial();  // eq. 8.2, B = 0.05 K
  std::mt19937_64 rng(81);
  std::normal_distribution<double> n(0.0, 1.0);
  const auto direction = [&] { return Eigen::Vector4d(n(rng), n(rng), n(rng), n(rng)).normalized(); };
  for (int trial = 0; trial < 40; ++trial) {
    const Eigen::Vector4d ref = random_posture(rng, 0.3);  // >= 0.3 rad from the gimbal
    const BallShoulderGains bg = BallShoulderGains::matched(gains, ref.head<3>());
    const Eigen::Vector4d a = direction(), b = direction(), c = direction(), d = direction();
    double previous = 0.0;
    for (double delta : {1e-2, 5e-3, 2.5e-3, 1.25e-3}) {
      const Eigen::Vector4d theta = ref + delta * a, phi = ref + delta * b, thetad = delta * c, phid = delta * d;
      const Eigen::Vector4d tau_angles = gains.K * (phi - theta) + gains.B * (phid - thetad);  // eq. 8.1
      const Mat3 E = shoulder_rate_jacobian(theta.head<3>());
      Eigen::Vector4d expected = tau_angles;
      expected.head<3>() = E.transpose().inverse() * tau_angles.head<3>();
      const BallArmState arm{shoulder_rotation(theta.head<3>()), E * thetad.head<3>(), theta[3], thetad[3]};
      const BallArmState zero{shoulder_rotation(phi.head<3>()), shoulder_rate_jacobian(phi.head<3>()) * phid.head<3>(),
                              phi[3], phid[3]};
      const double error = (ball_shoulder_torque(bg, arm, zero) - expected).norm();
      CAPTURE(trial, delta, error, previous, expected.norm());
      REQUIRE(error <= 0.2 * expected.norm());  // first order exact: the error is of the next order
      if (previous > 0.0) {
        const double ratio = previous / error;  // O(delta^2): 4 when delta halves
        CAPTURE(ratio);
        REQUIRE(ratio > 3.5);
        REQUIRE(ratio < 4.5);
      }
      previous = error;
    }
  }
  // The default reference J1 = J2 = J3 = 0 makes E a signed permutation: K_b is eq. 8.2 re-indexed.
  const BallShoulderGains bg = BallShoulderGains::matched(gains);
  REQUIRE(bg.K(1, 1) == gains.K(0, 0));  // body y is -J1's axis
  REQUIRE(bg.K(0, 0) == gains.K(1, 1));  // body x is -J2's
  REQUIRE(bg.K(2, 2) == gains.K(2, 2));
  REQUIRE_THROWS_WITH(BallShoulderGains::matched(gains, Vec3(0.0, -pi / 2, 0.0)), Catch::Contains("gimbal"));
}

TEST_CASE("the ball's zero-torque trajectory is minimum jerk on SO(3) between R(phi_i) and R(phi_f)", "[ball]") {
  Eigen::VectorXd phi_i(4), phi_f(4);
  phi_i << -1.4, 0.9, -0.4, 1.3;
  phi_f << 1.7, -1.0, -1.2, 0.3;
  const double t0 = 0.1, D = 0.95;
  const BallZeroTorque z(ZeroTorqueTrajectory::discrete(phi_i, phi_f, t0, D));
  BallArmState s, a, b;
  z.evaluate(0.0, s);
  REQUIRE((s.R - shoulder_rotation(phi_i.head<3>())).norm() < 1e-14);
  REQUIRE(s.w.norm() == 0.0);
  z.evaluate(t0 + D + 0.3, s);
  REQUIRE((s.R - shoulder_rotation(phi_f.head<3>())).norm() < 1e-12);
  REQUIRE(s.elbow == Approx(0.3).margin(1e-15));
  for (double t : {0.2, 0.5, 0.8, 1.0}) {  // w0 is R0's body rate: R0^T dR0/dt = [w0]x
    const double h = 1e-6;
    z.evaluate(t, s);
    z.evaluate(t + h, a);
    z.evaluate(t - h, b);
    const Mat3 W = s.R.transpose() * (a.R - b.R) / (2.0 * h);
    REQUIRE((W - skew(s.w)).norm() < 1e-6 * (1.0 + s.w.norm()));
    REQUIRE(s.elbow_rate == Approx((a.elbow - b.elbow) / (2.0 * h)).epsilon(1e-6));
  }
}

TEST_CASE("a movement through theta_2 = -pi/2: the ball shoulder runs, the angle shoulder fails naming J1/J3",
          "[ball][task]") {
  Eigen::VectorXd params(9);  // phi_2f = -pi/2: the zero-torque posture ends at the angles' gimbal
  params << -1.2, -1.2, 0.0, 0.8, 1.2, -1.5707963, 0.5, 0.5, 0.4;
  const auto task_for = [](const Model& model) {
    TaskOptions o;
    o.gains = ImpedanceGains::spatial();
    o.target = default_target(model, TaskKind::spatial, 2);
    o.duration = 2.0;
    return WhipTask(model, TaskKind::spatial, o);
  };
  const Model angles = spatial_arm(Shoulder::angles, 25), ball = spatial_arm(Shoulder::ball, 25);
  const TaskEvaluation a = task_for(angles).evaluate(params);
  CAPTURE(a.message);
  REQUIRE_FALSE(a.ok);
  REQUIRE(a.message.rfind("shoulder J1/J3 aligned (θ₂ = -1.5", 0) == 0);
  REQUIRE(a.message.find("node") == std::string::npos);
  double closest = 1.0;  // the ball's distance from the gimbal: theta_2 = asin((R e_z)_y) against -pi/2
  const TaskEvaluation b = task_for(ball).evaluate(params, [&](const TaskSample& s) {
    const double y = quaternion_rotation(s.q.data())(1, 2);
    closest = std::min(closest, std::asin(std::clamp(y, -1.0, 1.0)) + pi / 2);
  });
  CAPTURE(b.message, closest);
  REQUIRE(b.ok);
  REQUIRE(closest < 0.01);  // closer than the angle shoulder came (0.018 rad) before it failed
}
