// The linearised uniform chain of appendix A.2/A.3: M(0) = R^T M'_w R, and the
// stiffness of the rest posture, K + G = k I + R^T G'_w R, in relative angles.
#include <limits>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "apps/bench/baseline.hpp"
#include "core/builders.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/rnea.hpp"
#include "numeric_helpers.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;

namespace {


// theta = R q, R lower-triangular ones (eq. A.18).
Eigen::MatrixXd relative_to_absolute(int n) {
  return Eigen::MatrixXd::Ones(n, n).triangularView<Eigen::Lower>();
}

// M'_w / (m l^2): entry (i, j) (1-based) = N + 1 - max(i, j), the number of
// masses outboard of both links i and j.
Eigen::MatrixXd absolute_mass_pattern(int n) {
  Eigen::MatrixXd P(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) P(i, j) = n - std::max(i, j);  // 0-based: N + 1 - (max + 1)
  return P;
}

}  // namespace

TEST_CASE("Uniform chain mass matrix at rest is R^T M'_w R", "[linear][crba]") {
  const auto [l, m, k, b] = whip::test::fitted_node();
  for (int n : {1, 2, 5, 25, 50}) {
    const Model model = build_model(WhipSpec::uniform(n, l, m, k, b), ArmKind::none);
    REQUIRE(model.nv == n);
    REQUIRE(model.planar);
    Data data(model);
    const Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
    const Eigen::MatrixXd R = relative_to_absolute(n);
    // Integer products are exact in double (entries < 2^53); one rounding from m l^2.
    const Eigen::MatrixXd expected = (m * l * l) * (R.transpose() * absolute_mass_pattern(n) * R);
    // CRBA sums O(n) composite-inertia terms per entry, each rounded relative to
    // the largest entry: 4 n eps max|M|.
    const double tol = 4.0 * n * kEps * expected.cwiseAbs().maxCoeff();
    for (bool general : {false, true}) {
      baseline::Scratch scratch(model);
      const Eigen::MatrixXd M = general ? baseline::crba(model, scratch, q0) : crba(model, data, q0);
      CAPTURE(n, general, (M - expected).cwiseAbs().maxCoeff(), tol);
      REQUIRE((M - expected).cwiseAbs().maxCoeff() <= tol);
    }
    // Spot check of the closed form itself: M(1,1) = m l^2 sum_{i=1}^{N} i^2 (i
    // masses at distance i l for q1 only).
    REQUIRE(expected(0, 0) == Approx(m * l * l * n * (n + 1) * (2 * n + 1) / 6.0).epsilon(1e-14));
  }
}

TEST_CASE("Uniform chain stiffness and damping at rest are k I + R^T G'_w R and b I", "[linear][rnea]") {
  // V = sum_i m g z_i + 1/2 k sum q_i^2, z_i = -l sum_{j<=i} cos th_j: the gravity
  // Hessian in absolute angles is G'_w = m g l diag(N + 1 - i), and springs on the
  // relative angles give k I. The static torque rnea(q, 0, 0) = dV/dq, so its
  // Jacobian at q = 0 is the stiffness; the damping is d rnea / d qd = b I.
  const double l = 0.1, m = 0.1, k = 0.05, b = 0.005, g = 9.81;
  for (int n : {1, 2, 5, 25}) {
    const Model model = build_model(WhipSpec::uniform(n, l, m, k, b), ArmKind::none);
    Data data(model);
    const Eigen::MatrixXd R = relative_to_absolute(n);
    Eigen::MatrixXd Gabs = Eigen::MatrixXd::Zero(n, n);
    for (int i = 0; i < n; ++i) Gabs(i, i) = m * g * l * (n - i);
    const Eigen::MatrixXd K_expected = k * Eigen::MatrixXd::Identity(n, n) + R.transpose() * Gabs * R;
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
    const double h = 1e-5;
    Eigen::MatrixXd K(n, n), B(n, n);
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd dq = zero;
      dq[j] = h;
      const Eigen::VectorXd tp = rnea(model, data, dq, zero, zero);
      const Eigen::VectorXd tm = rnea(model, data, -dq, zero, zero);
      K.col(j) = (tp - tm) / (2.0 * h);
      const Eigen::VectorXd vp = rnea(model, data, zero, dq, zero);
      const Eigen::VectorXd vm = rnea(model, data, zero, -dq, zero);
      B.col(j) = (vp - vm) / (2.0 * h);
    }
    // Central differences: truncation h^2/6 |d^3 tau/dq^3| <~ 1e-10 max|K| (the
    // gravity terms are sines with unit frequency), round-off eps |tau| / h ~ 1e-11 max|K|.
    const double ktol = 1e-8 * K_expected.cwiseAbs().maxCoeff();
    CAPTURE(n, (K - K_expected).cwiseAbs().maxCoeff(), ktol);
    REQUIRE((K - K_expected).cwiseAbs().maxCoeff() <= ktol);
    // rnea at q = 0 is b qd + a quadratic velocity term (zero at q = 0 for a
    // straight chain, and even in qd anyway): the central difference is exact up
    // to round-off eps |tau| / h.
    CAPTURE((B - b * Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff());
    REQUIRE((B - b * Eigen::MatrixXd::Identity(n, n)).cwiseAbs().maxCoeff() <= 1e-9 * b);
  }
}
