// Linear modes (thesis ch. 5, 6, appendix A): closed forms, the analytic
// matrices against the engine's linearisation, the thesis's numbers, and the
// identification of k and b from the lowest mode.
#include <cmath>
#include <tuple>
#include <vector>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "core/constants.hpp"
#include "core/builders.hpp"
#include "dynamics/linearization.hpp"
#include "optimize/signal/modal_fit.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;

namespace {

constexpr double g = 9.81;

double max_abs(const Eigen::MatrixXd& X) { return X.cwiseAbs().maxCoeff(); }
double rel_diff(const Eigen::MatrixXd& X, const Eigen::MatrixXd& Y) {
  const double s = std::max(max_abs(X), max_abs(Y));
  return s == 0.0 ? 0.0 : max_abs(X - Y) / s;
}

WhipSpec tapered_spec(int n, double radius) {
  WhipSpec w;
  for (int i = 0; i < n; ++i) {
    const double s = 1.0 - 0.6 * i / std::max(1, n - 1);  // tip 40 % of the handle
    w.mass.push_back(0.03 * s * s);
    w.length.push_back(0.08 + 0.03 * std::sin(1.3 * i));
    w.stiffness.push_back(0.3 * s * s * s + 0.01 * i);
    w.damping.push_back(0.002 * (1.0 + 0.5 * std::cos(0.7 * i)));
  }
  w.node_radius = radius;
  return w;
}

std::vector<double> frequencies(const ModalAnalysis& a) {
  std::vector<double> f;
  for (const Mode& m : a.modes) f.push_back(m.frequency_hz);
  return f;
}

}  // namespace

TEST_CASE("N = 1: omega^2 = g/l + k/(m l^2)", "[linear][modes]") {
  const whip::test::FittedNode fitted = whip::test::fitted_node();
  for (const auto& [l, m, k] : std::vector<std::tuple<double, double, double>>{
           {0.1, 0.02, 0.05}, {fitted.l, fitted.m, fitted.k}, {1.0, 1.0, 0.0}, {0.3, 2.5, 7.0}}) {
    const ModalAnalysis a = modal_analysis(linearize_analytic(WhipSpec::uniform(1, l, m, k, 0.0), g));
    REQUIRE(a.undamped);
    REQUIRE(a.modes.size() == 1);
    REQUIRE(a.real_eigenvalues.empty());
    const double w = 2.0 * pi * a.modes[0].frequency_hz;
    const double expected = g / l + k / (m * l * l);
    CAPTURE(l, m, k, w * w, expected);
    REQUIRE(std::abs(w * w - expected) <= 1e-12 * expected);
    REQUIRE(std::isinf(a.modes[0].decay_time_s));
    REQUIRE(a.modes[0].shape[0] == Approx(1.0));
  }
}

TEST_CASE("N = 2: the hand-derived characteristic polynomial", "[linear][modes]") {
  const whip::test::FittedNode fitted = whip::test::fitted_node();
  // Absolute angles, a = m l^2, c = m g l: det(K' + G' - x M') with
  //   M' = a [2 1; 1 1], G' = c diag(2, 1), K' = k [2 -1; -1 1]
  //   = 2 (k + c - a x)^2 - (k + a x)^2 = a^2 x^2 - (6k + 4c) a x + k^2 + 4kc + 2c^2,
  // discriminant 8 (2k + c)^2, so x = omega^2 = [(3k + 2c) -+ sqrt(2) (2k + c)] / a.
  // (k = 0: the double pendulum's (2 -+ sqrt 2) g/l.)
  for (const auto& [l, m, k] : std::vector<std::tuple<double, double, double>>{
           {0.1, 0.02, 0.05}, {fitted.l, fitted.m, fitted.k}, {0.5, 0.3, 0.0}, {0.2, 0.1, 3.0}}) {
    const double a = m * l * l, c = m * g * l;
    const double x1 = ((3 * k + 2 * c) - std::sqrt(2.0) * (2 * k + c)) / a;
    const double x2 = ((3 * k + 2 * c) + std::sqrt(2.0) * (2 * k + c)) / a;
    const ModalAnalysis an = modal_analysis(linearize_analytic(WhipSpec::uniform(2, l, m, k, 0.0), g));
    REQUIRE(an.modes.size() == 2);
    const double f1 = std::sqrt(x1) / (2 * pi), f2 = std::sqrt(x2) / (2 * pi);
    CAPTURE(l, m, k, an.modes[0].frequency_hz, f1, an.modes[1].frequency_hz, f2);
    REQUIRE(std::abs(an.modes[0].frequency_hz - f1) <= 1e-10 * f1);
    REQUIRE(std::abs(an.modes[1].frequency_hz - f2) <= 1e-10 * f2);
    // Both roots make the polynomial vanish (relative to its terms).
    for (double x : {x1, x2}) {
      const double p = a * a * x * x - (6 * k + 4 * c) * a * x + (k * k + 4 * k * c + 2 * c * c);
      REQUIRE(std::abs(p) <= 1e-12 * (a * a * x * x + (6 * k + 4 * c) * a * x));
    }
  }
}

TEST_CASE("Analytic matrices: A.17 uniform pattern, congruent forms, printed A.19 products", "[linear][modes]") {
  const int n = 6;
  const double l = 0.1, m = 0.02, k = 0.05, b = 0.001;
  const WhipSpec w = WhipSpec::uniform(n, l, m, k, b);
  const ChainMatrices abs = absolute_chain_matrices(w, g);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      REQUIRE(abs.M(i, j) == Approx(m * l * l * (n - std::max(i, j))).epsilon(1e-15));
      REQUIRE(abs.G(i, j) == (i == j ? Approx(m * g * l * (n - i)) : Approx(0.0)));
      const double kij = i == j ? (i == n - 1 ? 1.0 : 2.0) : (std::abs(i - j) == 1 ? -1.0 : 0.0);
      REQUIRE(abs.K(i, j) == Approx(k * kij).margin(1e-18));
      REQUIRE(abs.B(i, j) == Approx(b * kij).margin(1e-18));
    }
  const ChainMatrices rel = relative_chain_matrices(w, g);
  const Eigen::MatrixXd R = relative_to_absolute(n);
  REQUIRE(max_abs(rel.M - rel.M.transpose()) == 0.0);
  REQUIRE(max_abs(rel.G - rel.G.transpose()) == 0.0);
  REQUIRE(rel_diff(rel.K, R.transpose() * abs.K * R) <= 1e-14);
  REQUIRE(rel_diff(rel.B, R.transpose() * abs.B * R) <= 1e-14);
  REQUIRE(rel_diff(rel.K, k * Eigen::MatrixXd::Identity(n, n)) == 0.0);
  // A.19 as printed is M'R, (K' + G')R, B'R: not symmetric, same state matrix.
  const Eigen::MatrixXd MR = abs.M * R;
  REQUIRE(max_abs(MR - MR.transpose()) > 0.0);
  REQUIRE(MR(0, 0) == Approx(m * l * l * n * (n + 1) / 2.0));  // sum_{i=1}^N i
  const Eigen::MatrixXd A_printed_stiff = -MR.lu().solve((abs.K + abs.G) * R);
  const Eigen::MatrixXd A_printed_damp = -MR.lu().solve(abs.B * R);
  const Linearization lin = linearize_analytic(w, g);
  REQUIRE(rel_diff(lin.dqdd_dq, A_printed_stiff) <= 1e-12);
  REQUIRE(rel_diff(lin.dqdd_dqd, A_printed_damp) <= 1e-12);
}

TEST_CASE("Engine linearisation (central differences of ABA) equals the analytic matrices", "[linear][modes][engine]") {
  // Steps (LinearizeOptions): positions h = 1e-6 rad (truncation C h^2 with C ~ 18
  // measured at N = 25, round-off <= eps / h: ~ 1e-10 relative); velocities
  // h = 1e-3 rad/s (qdd is exactly quadratic in qd at fixed q, so the central
  // difference is exact up to round-off). Measured: <= 2e-11 relative.
  // Tolerance 1e-7 relative, as the issue asks of central differences.
  std::vector<WhipSpec> specs = {WhipSpec::uniform(1, 0.1, 0.02, 0.05, 0.001),
                                 WhipSpec::uniform(3, 0.1, 0.02, 0.05, 0.0005),
                                 whip::test::fitted_spec(25), tapered_spec(2, 0.0),
                                 tapered_spec(7, 0.0), tapered_spec(20, 0.0), tapered_spec(9, 0.01)};
  for (std::size_t s = 0; s < specs.size(); ++s) {
    const WhipSpec& w = specs[s];
    const Model model = build_model(w, ArmKind::none);
    const Linearization an = linearize_analytic(w, g);
    const Linearization en = linearize_engine(model);
    CAPTURE(s, w.nodes(), rel_diff(an.dqdd_dq, en.dqdd_dq), rel_diff(an.dqdd_dqd, en.dqdd_dqd),
            rel_diff(an.stiffness, en.stiffness), rel_diff(an.damping, en.damping), rel_diff(an.M, en.M));
    REQUIRE(rel_diff(an.M, en.M) <= 1e-12);
    REQUIRE(rel_diff(an.dqdd_dq, en.dqdd_dq) <= 1e-7);
    REQUIRE(rel_diff(an.dqdd_dqd, en.dqdd_dqd) <= 1e-7);
    REQUIRE(rel_diff(an.stiffness, en.stiffness) <= 1e-7);
    REQUIRE(rel_diff(an.damping, en.damping) <= 1e-7);
    REQUIRE(rel_diff(state_matrix(an), state_matrix(en)) <= 1e-7);
    // Tapered relative forms: K = diag(k), B = diag(b).
    REQUIRE(rel_diff(relative_chain_matrices(w, g).B,
                     Eigen::Map<const Eigen::VectorXd>(w.damping.data(), w.nodes()).asDiagonal().toDenseMatrix()) == 0.0);
  }
}

TEST_CASE("Thesis figure 5-1 chain (3, 0.1, 0.02, 0.05, b)", "[linear][modes]") {
  const WhipSpec w0 = WhipSpec::uniform(3, 0.1, 0.02, 0.05, 0.0);
  const ModalAnalysis a = modal_analysis(linearize_analytic(w0, g));
  const std::vector<double> f = frequencies(a);
  REQUIRE(f.size() == 3);
  CAPTURE(f[0], f[1], f[2]);
  REQUIRE(f[0] == Approx(1.16840).margin(1e-5));
  REQUIRE(f[1] == Approx(4.28104).margin(1e-5));
  REQUIRE(f[2] == Approx(8.86919).margin(1e-5));
  // The engine gives the same frequencies.
  const std::vector<double> fe = frequencies(modal_analysis(linearize_engine(build_model(w0, ArmKind::none))));
  REQUIRE(fe.size() == 3);
  for (int i = 0; i < 3; ++i) REQUIRE(fe[i] == Approx(f[i]).epsilon(1e-8));
  for (double b : {0.0005, 0.001}) {
    const ModalAnalysis d = modal_analysis(linearize_analytic(WhipSpec::uniform(3, 0.1, 0.02, 0.05, b), g));
    REQUIRE_FALSE(d.undamped);
    REQUIRE(d.modes.size() == 3);
    CAPTURE(b, d.modes[0].decay_time_s, d.modes[1].decay_time_s, d.modes[2].decay_time_s);
    REQUIRE(d.modes[0].decay_time_s > d.modes[1].decay_time_s);
    REQUIRE(d.modes[1].decay_time_s > d.modes[2].decay_time_s);
    REQUIRE(d.modes[0].damping_ratio < d.modes[1].damping_ratio);
    REQUIRE(d.modes[1].damping_ratio < d.modes[2].damping_ratio);
    for (const Mode& m : d.modes) REQUIRE(m.eigenvalue.real() < 0.0);
  }
}

TEST_CASE("Fitted whip (table 6.1): lowest mode and overdamped rest", "[linear][modes]") {
  const WhipSpec w = whip::test::fitted_spec(25);
  const ModalAnalysis a = modal_analysis(linearize_analytic(w, g));
  REQUIRE(a.modes.size() == 3);
  REQUIRE(a.real_eigenvalues.size() == 44);
  CAPTURE(a.modes[0].frequency_hz, a.modes[0].decay_time_s);
  REQUIRE(a.modes[0].frequency_hz == Approx(0.45001).margin(1e-5));
  REQUIRE(a.modes[0].decay_time_s == Approx(29.17).margin(0.01));
  for (double r : a.real_eigenvalues) REQUIRE(r < 0.0);
  // The engine path agrees.
  const ModalAnalysis e = modal_analysis(linearize_engine(build_model(w, ArmKind::none)));
  REQUIRE(e.modes.size() == 3);
  REQUIRE(e.real_eigenvalues.size() == 44);
  REQUIRE(e.modes[0].frequency_hz == Approx(a.modes[0].frequency_hz).epsilon(1e-7));
  REQUIRE(e.modes[0].decay_time_s == Approx(a.modes[0].decay_time_s).epsilon(1e-7));
}

TEST_CASE("fit: k and b of table 6.1 from the lowest mode", "[linear][fit]") {
  ModalFitTarget t;
  t.frequency_hz = 0.45;
  t.decay_time_s = 29.24;
  t.nodes = 25;
  t.total_length = 1.8;
  t.total_mass = 0.3;
  const ModalFitResult r = fit_lowest_mode(t);
  CAPTURE(r.stiffness, r.damping, r.frequency_hz, r.decay_time_s, r.start_stiffness, r.start_damping, r.message);
  REQUIRE(r.converged);
  REQUIRE(r.stiffness == Approx(0.2416).margin(0.0005));
  REQUIRE(r.damping == Approx(0.0917).margin(0.0005));
  REQUIRE(r.frequency_hz == Approx(0.45).epsilon(1e-8));
  REQUIRE(r.decay_time_s == Approx(29.24).epsilon(1e-8));

  SECTION("no positive solution below the k = 0 frequency") {
    ModalFitTarget low = t;
    low.frequency_hz = 0.44;
    const ModalFitResult bad = fit_lowest_mode(low);
    REQUIRE_FALSE(bad.feasible);
    REQUIRE_FALSE(bad.converged);
    REQUIRE(bad.zero_stiffness_frequency_hz == Approx(0.4424).margin(1e-4));
    REQUIRE_FALSE(bad.message.empty());
  }
  SECTION("positive solutions for other N") {
    for (int n : {1, 2, 10, 38, 39, 47, 50}) {  // 38, 39, 47: a heavily damped pair lies below the fundamental
      ModalFitTarget tn = t;
      tn.nodes = n;
      const ModalFitResult rn = fit_lowest_mode(tn);
      CAPTURE(n, rn.message, rn.stiffness, rn.damping);
      REQUIRE(rn.converged);
      REQUIRE(rn.stiffness > 0.0);
      REQUIRE(rn.damping > 0.0);
    }
  }
}
