// Zero-torque trajectory (eq. 7.5 / B.18) and gravity compensation (eq. 7.3, 7.4).
#include <catch2/catch.hpp>

#include "control/gravity_compensation.hpp"
#include "control/min_jerk.hpp"
#include "core/builders.hpp"
#include "dynamics/aba.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;

TEST_CASE("minimum-jerk profile matches eq. B.18", "[control]") {
  const double D = 0.8, t0 = 0.1;
  Eigen::VectorXd a(2), b(2);
  a << -1.3, 0.2;
  b << 1.5, 0.9;
  const auto traj = ZeroTorqueTrajectory::discrete(a, b, t0, D);
  Eigen::VectorXd phi(2), phid(2);
  for (double u : {0.0, 0.1, 0.25, 0.5, 0.77, 1.0}) {
    traj.evaluate(t0 + u * D, phi, phid);
    const double s = 10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5);
    const double sd = (30 * u * u - 60 * u * u * u + 30 * u * u * u * u) / D;
    for (int j = 0; j < 2; ++j) {
      REQUIRE(phi[j] == Approx(a[j] + (b[j] - a[j]) * s).margin(1e-15));
      REQUIRE(phid[j] == Approx((b[j] - a[j]) * sd).margin(1e-14));
    }
  }
  // Rest to rest: zero velocity at both ends and outside; zero acceleration at the ends
  // (central difference of the velocity, O(dt^2) exact for the quartic).
  const double dt = 1e-6;
  for (double t : {t0, t0 + D}) {
    traj.evaluate(t, phi, phid);
    REQUIRE(phid.cwiseAbs().maxCoeff() < 1e-15);
    Eigen::VectorXd p1(2), v1(2), p2(2), v2(2);
    traj.evaluate(t + dt, p1, v1);
    traj.evaluate(t - dt, p2, v2);
    REQUIRE(((v1 - v2) / (2 * dt)).cwiseAbs().maxCoeff() < 1e-4);  // ~ 60 (b-a)/D^3 dt
  }
  traj.evaluate(t0 - 0.05, phi, phid);
  REQUIRE((phi - a).norm() == 0.0);
  traj.evaluate(t0 + D + 1.0, phi, phid);
  REQUIRE((phi - b).norm() < 1e-15);
  REQUIRE(phid.norm() == 0.0);
  // Peak speed 1.875 (x_f - x_i) / D at the midpoint.
  traj.evaluate(t0 + 0.5 * D, phi, phid);
  for (int j = 0; j < 2; ++j) REQUIRE(phid[j] == Approx(1.875 * (b[j] - a[j]) / D).epsilon(1e-14));
}

TEST_CASE("a sum of submovements superposes (eq. 2.2)", "[control]") {
  Eigen::VectorXd x0 = Eigen::VectorXd::Constant(1, 0.3);
  Submovement s1{Eigen::VectorXd::Constant(1, 1.0), 0.0, 1.0}, s2{Eigen::VectorXd::Constant(1, -0.4), 0.6, 0.5};
  ZeroTorqueTrajectory both(x0, {s1, s2});
  Eigen::VectorXd phi(1), phid(1);
  both.evaluate(0.8, phi, phid);
  REQUIRE(phi[0] == Approx(0.3 + min_jerk_position(0.8) - 0.4 * min_jerk_position(0.4)).epsilon(1e-15));
  REQUIRE(phid[0] == Approx(min_jerk_velocity(0.8) - 0.4 * min_jerk_velocity(0.4) / 0.5).epsilon(1e-14));
  REQUIRE(both.breakpoints() == std::vector<double>{0.0, 1.0, 0.6, 1.1});
}

TEST_CASE("gravity compensation balances the arm with the whip hanging straight down", "[control]") {
  // At rest with the whip vertical, tau_G is exactly the static torque, so every
  // joint acceleration vanishes (to round-off of ABA, ~1e-13 at these scales).
  for (bool spatial : {false, true}) {
    WhipSpec w = whip::test::fitted_spec(25);
    w.spatial = spatial;
    w.node_radius = spatial ? default_spatial_node_radius : 0.0;
    const Model model = build_model(w, spatial ? ArmKind::spatial : ArmKind::planar);
    Data data(model);
    GravityCompensation gc(model);
    const int arm = model.summary.arm_dof;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nv), qd = Eigen::VectorXd::Zero(model.nv);
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nv), tau_g(arm);
    if (spatial) {
      q.head(4) << -0.7, 0.0, 0.0, 0.9;  // J2 = J3 = 0: the handle hangs straight with the y hinge alone
      q[model.summary.first_whip_joint + 1] = -(q[0] + q[3]);
    } else {
      q.head(2) << -0.7, 0.9;
      q[model.summary.first_whip_joint] = -(q[0] + q[1]);
    }
    gc.compute(model, data, q, tau_g);
    tau.head(arm) = tau_g;
    REQUIRE(aba(model, data, q, qd, tau) == Status::ok);
    CAPTURE(spatial);
    REQUIRE(data.qdd.cwiseAbs().maxCoeff() < 1e-11);
  }
}
