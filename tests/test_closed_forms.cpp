// Forward dynamics of the one- and two-node planar pendulum against closed
// forms derived by hand (Lagrange's equations), for the ABA passes and the 6-D baseline.
#include <cmath>
#include <limits>
#include <random>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "core/constants.hpp"
#include "apps/bench/baseline.hpp"
#include "core/builders.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/crba.hpp"
#include "numeric_helpers.hpp"

using namespace whip;

namespace {

constexpr double kG = 9.81;

// The engine's ABA and the general 6-D baseline, so each is checked on its own.
Eigen::VectorXd engine_qdd(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                           const Eigen::VectorXd& tau, bool general) {
  if (general) {
    baseline::Scratch s(model);
    REQUIRE(baseline::aba(model, s, q, qd, tau) == Status::ok);
    return s.qdd;
  }
  Data data(model);
  REQUIRE(aba(model, data, q, qd, tau) == Status::ok);
  return data.qdd;
}

// Double pendulum, point masses m1, m2 at the ends of massless links l1, l2.
// Absolute angles theta (from -z, positive toward +x):
//   x1 = l1 sin th1, z1 = -l1 cos th1, x2 = x1 + l2 sin th2, z2 = z1 - l2 cos th2
//   T = 1/2 (m1 + m2) l1^2 th1d^2 + 1/2 m2 l2^2 th2d^2 + m2 l1 l2 cos(th1 - th2) th1d th2d
//   V = -(m1 + m2) g l1 cos th1 - m2 g l2 cos th2 + 1/2 k1 th1^2 + 1/2 k2 (th2 - th1)^2
// Lagrange (d/dt dL/dthd - dL/dth = Q):
//   (m1+m2) l1^2 th1dd + m2 l1 l2 c12 th2dd + m2 l1 l2 s12 th2d^2 + (m1+m2) g l1 sin th1
//       = -k1 th1 + k2 (th2 - th1) + Q1
//   m2 l2^2 th2dd + m2 l1 l2 c12 th1dd - m2 l1 l2 s12 th1d^2 + m2 g l2 sin th2
//       = -k2 (th2 - th1) + Q2
// with c12 = cos(th1 - th2), s12 = sin(th1 - th2). The joint torques act on the
// relative angles q = R^-1 theta (q1 = th1, q2 = th2 - th1): dampers -b_i qd_i and
// applied tau_i give Q_q = tau - B qd, and virtual work Q_q . dq = Q_th . dth
// gives Q_th = R^-T Q_q, i.e. Q1 = Qq1 - Qq2, Q2 = Qq2.
struct DoublePendulum {
  double m1, m2, l1, l2, k1, k2, b1, b2;

  // Relative-angle state in, relative-angle accelerations out.
  Eigen::Vector2d qdd(const Eigen::Vector2d& q, const Eigen::Vector2d& qd, const Eigen::Vector2d& tau) const {
    const double th1 = q[0], th2 = q[0] + q[1];
    const double th1d = qd[0], th2d = qd[0] + qd[1];
    const double c12 = std::cos(th1 - th2), s12 = std::sin(th1 - th2);
    const double Qq1 = tau[0] - b1 * qd[0], Qq2 = tau[1] - b2 * qd[1];
    const double Q1 = Qq1 - Qq2, Q2 = Qq2;
    Eigen::Matrix2d A;
    A << (m1 + m2) * l1 * l1, m2 * l1 * l2 * c12,  //
        m2 * l1 * l2 * c12, m2 * l2 * l2;
    Eigen::Vector2d rhs;
    rhs[0] = Q1 - k1 * th1 + k2 * (th2 - th1) - m2 * l1 * l2 * s12 * th2d * th2d - (m1 + m2) * kG * l1 * std::sin(th1);
    rhs[1] = Q2 - k2 * (th2 - th1) + m2 * l1 * l2 * s12 * th1d * th1d - m2 * kG * l2 * std::sin(th2);
    const Eigen::Vector2d thdd = A.inverse() * rhs;  // 2x2: Cramer's rule
    return Eigen::Vector2d(thdd[0], thdd[1] - thdd[0]);  // qdd = R^-1 thdd
  }

  WhipSpec spec() const {
    WhipSpec w;
    w.mass = {m1, m2};
    w.length = {l1, l2};
    w.stiffness = {k1, k2};
    w.damping = {b1, b2};
    return w;
  }
};

}  // namespace

TEST_CASE("Single pendulum with spring and damper matches the closed form", "[closed_form]") {
  // m l^2 qdd = tau - m g l sin q - k q - b qd (plus 2/5 m r^2 for a sphere of radius r).
  const double m = 0.3, l = 0.7, k = 0.4, b = 0.05;
  const double states[][3] = {{0.0, 0.0, 0.0},  {0.3, -1.2, 0.1}, {-2.0, 4.0, -0.7},
                              {3.0, 0.5, 1.5},  {1.5707963267948966, 0.0, 0.0}, {-0.8, -6.0, 0.0}};
  for (double r : {0.0, 0.05}) {
    WhipSpec w = WhipSpec::uniform(1, l, m, k, b);
    w.node_radius = r;
    const Model model = build_model(w, ArmKind::none);
    REQUIRE(model.nv == 1);
    REQUIRE(model.planar);
    const double inertia = m * l * l + 0.4 * m * r * r;
    for (const auto& st : states) {
      Eigen::VectorXd q(1), qd(1), tau(1);
      q << st[0];
      qd << st[1];
      tau << st[2];
      const double expected = (tau[0] - m * kG * l * std::sin(q[0]) - k * q[0] - b * qd[0]) / inertia;
      // A handful of flops on terms of size |tau| + m g l + k|q| + b|qd|: 16 eps of that scale.
      const double scale = (std::abs(tau[0]) + m * kG * l + k * std::abs(q[0]) + b * std::abs(qd[0])) / inertia;
      for (bool general : {false, true}) {
        CAPTURE(r, q[0], qd[0], tau[0], general);
        const double got = engine_qdd(model, q, qd, tau, general)[0];
        REQUIRE(std::abs(got - expected) <= 16.0 * kEps * scale);
      }
    }
  }
}

TEST_CASE("Double pendulum matches hand-derived Lagrange equations", "[closed_form]") {
  const DoublePendulum uniform{0.2, 0.2, 0.5, 0.5, 0.3, 0.3, 0.02, 0.02};
  const DoublePendulum tapered{0.35, 0.04, 0.6, 0.18, 0.9, 0.07, 0.05, 0.004};
  const DoublePendulum light_tip{1.0, 1e-3, 0.3, 0.05, 0.0, 0.0, 0.0, 0.0};  // badly conditioned M
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> angle(-pi, pi), rate(-6.0, 6.0), torque(-1.0, 1.0);
  for (const DoublePendulum& p : {uniform, tapered, light_tip}) {
    const Model model = build_model(p.spec(), ArmKind::none);
    REQUIRE(model.nv == 2);
    REQUIRE(model.planar);
    Data data(model);
    for (int trial = 0; trial < 200; ++trial) {
      const Eigen::Vector2d q(angle(rng), angle(rng)), qd(rate(rng), rate(rng)), tau(torque(rng), torque(rng));
      const Eigen::Vector2d expected = p.qdd(q, qd, tau);
      // Both sides solve a 2x2 system: error <= c eps cond(M) |qdd|. cond(M_q) and
      // cond(A_theta) differ by at most cond(R)^2 ~ 6.9, folded into c = 100.
      const double tol = 100.0 * kEps * condition_number(crba(model, data, q)) * std::max(1.0, expected.cwiseAbs().maxCoeff());
      for (bool general : {false, true}) {
        const Eigen::VectorXd got = engine_qdd(model, q, qd, tau, general);
        CAPTURE(p.m1, p.m2, trial, q.transpose(), qd.transpose(), tau.transpose(), got.transpose(),
                expected.transpose(), general);
        REQUIRE((got - expected).cwiseAbs().maxCoeff() <= tol);
      }
    }
  }
}
