// Energy: the power balance dE/dt = qd^T (tau - B qd) along an accurate RK4
// trajectory, T = 1/2 qd^T M qd, and the gravity energy of simple poses.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "core/builders.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/energy.hpp"
#include "numeric_helpers.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;

namespace {


// Smooth, time-varying applied torque: a different sinusoid on every joint.
Eigen::VectorXd applied_torque(int n, double t) {
  Eigen::VectorXd tau(n);
  for (int i = 0; i < n; ++i) tau[i] = 0.03 * std::sin((3.0 + i) * t + 0.4 * i) / (1.0 + i);
  return tau;
}

struct State {
  Eigen::VectorXd q, qd;
};

// Classic fixed-step RK4 on (q, qd) with qdd from ABA.
class Rk4 {
 public:
  explicit Rk4(const Model& model) : model_(model), data_(model) {}

  Eigen::VectorXd accel(const Eigen::VectorXd& q, const Eigen::VectorXd& qd, double t) {
    if (aba(model_, data_, q, qd, applied_torque(model_.nv, t)) != Status::ok) FAIL("ABA reported a singular state");
    return data_.qdd;
  }

  State step(const State& s, double t, double h) {
    const Eigen::VectorXd k1q = s.qd, k1v = accel(s.q, s.qd, t);
    const Eigen::VectorXd k2q = s.qd + 0.5 * h * k1v, k2v = accel(s.q + 0.5 * h * k1q, k2q, t + 0.5 * h);
    const Eigen::VectorXd k3q = s.qd + 0.5 * h * k2v, k3v = accel(s.q + 0.5 * h * k2q, k3q, t + 0.5 * h);
    const Eigen::VectorXd k4q = s.qd + h * k3v, k4v = accel(s.q + h * k3q, k4q, t + h);
    return {s.q + h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q), s.qd + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v)};
  }

 private:
  const Model& model_;
  Data data_;
};

void check_power_balance(const Model& model, const State& start) {
  const double h = 1e-4;
  const int steps = 3000;  // 0.3 s
  Rk4 rk4(model);
  Data data(model);
  std::vector<State> traj{start};
  std::vector<double> E, E_abs;  // total energy, and |T| + |V_g| + |V_s| for round-off
  auto record = [&](const State& x) {
    const Energy e = energy(model, data, x.q, x.qd);
    E.push_back(e.total());
    E_abs.push_back(std::abs(e.kinetic) + std::abs(e.gravity) + std::abs(e.spring));
  };
  record(start);
  for (int s = 0; s < steps; ++s) {
    traj.push_back(rk4.step(traj.back(), s * h, h));
    record(traj.back());
  }
  // dE/dt by the fourth-order central difference D_h = (E_{-2} - 8 E_{-1} + 8 E_1 - E_2) / 12h.
  auto D = [&](int s, int k) {  // the same stencil with step k h
    return (E[s - 2 * k] - 8.0 * E[s - k] + 8.0 * E[s + k] - E[s + 2 * k]) / (12.0 * k * h);
  };
  const int first = 4, last = steps - 4, n = last - first + 1;
  std::vector<double> err(n), estimate(n);
  double e_scale = 0.0, damping_power = 0.0, applied_power = 0.0;
  for (double x : E_abs) e_scale = std::max(e_scale, x);
  for (int s = first; s <= last; ++s) {
    const State& x = traj[s];
    const double t = s * h;
    const double p_applied = x.qd.dot(applied_torque(model.nv, t));
    const double p_damping = -x.qd.dot(model.damping.cwiseProduct(x.qd));
    applied_power = std::max(applied_power, std::abs(p_applied));
    damping_power = std::max(damping_power, std::abs(p_damping));
    err[s - first] = std::abs(D(s, 1) - (p_applied + p_damping));
    // Two O(h^4) error sources, each estimated where it arises:
    // - truncation h^4/30 E^(5): D_h - D_2h = -15 h^4/30 E^(5), so |D_h - D_2h| / 15;
    // - RK4 follows a modified equation whose O(h^4) defect changes E too: one 2h
    //   step and two h steps differ by 30 local errors of an h step.
    const State two = rk4.step(rk4.step(x, t, h), t + h, h), one = rk4.step(x, t, 2.0 * h);
    const double defect =
        std::abs(energy(model, data, two.q, two.qd).total() - energy(model, data, one.q, one.qd).total()) / (30.0 * h);
    estimate[s - first] = std::abs(D(s, 1) - D(s, 2)) / 15.0 + defect;
  }
  // Tolerance: twice the largest estimate within +-10 steps (an estimate can
  // vanish where E^(5) changes sign; its neighbours cannot), plus round-off: each
  // energy carries ~10 eps of |T| + |V|, amplified by the stencil's sum|w| / 12h = 1.5 / h.
  const double round_off = 1.5 * 10.0 * kEps * e_scale / h;
  double worst_ratio = 0.0, worst = 0.0, tol = 0.0;
  for (int i = 0; i < n; ++i) {
    double envelope = 0.0;
    for (int j = std::max(0, i - 10); j <= std::min(n - 1, i + 10); ++j) envelope = std::max(envelope, estimate[j]);
    const double tol_i = 2.0 * envelope + round_off;
    if (err[i] / tol_i > worst_ratio) {
      worst_ratio = err[i] / tol_i;
      worst = err[i];
      tol = tol_i;
    }
  }
  CAPTURE(worst, tol, worst_ratio, round_off, damping_power, applied_power);
  REQUIRE(worst_ratio <= 1.0);
  // The check is sharp: a wrong sign or factor on either power term would miss by
  // far more than the tolerance.
  const double max_tol = 2.0 * *std::max_element(estimate.begin(), estimate.end()) + round_off;
  REQUIRE(damping_power > 1e4 * max_tol);
  REQUIRE(applied_power > 1e4 * max_tol);
}

double relative_difference(double a, double b) { return std::abs(a - b) / std::max(1e-300, std::abs(b)); }

}  // namespace

TEST_CASE("Energy rate equals the power of dampers and applied torques (planar)", "[energy]") {
  const Model model = build_model(WhipSpec::uniform(4, 0.1, 0.1, 0.05, 0.02), ArmKind::none);
  REQUIRE(model.planar);
  State s{Eigen::VectorXd(4), Eigen::VectorXd(4)};
  s.q << 0.6, -0.3, 0.4, 0.2;
  s.qd << 1.0, -2.0, 0.5, 3.0;
  check_power_balance(model, s);
}

TEST_CASE("Energy rate equals the power of dampers and applied torques (spatial)", "[energy]") {
  WhipSpec w = WhipSpec::uniform(3, 0.1, 0.1, 0.05, 0.02);
  w.spatial = true;
  w.node_radius = 0.02;  // rotational inertia in the balance too
  const Model model = build_model(w, ArmKind::none);
  REQUIRE_FALSE(model.planar);
  REQUIRE(model.nv == 6);
  State s{Eigen::VectorXd(6), Eigen::VectorXd(6)};
  s.q << 0.3, 0.6, -0.2, -0.3, 0.25, 0.4;
  s.qd << -1.0, 1.0, 2.0, -2.0, 0.5, 3.0;
  check_power_balance(model, s);
}

TEST_CASE("Kinetic energy is 1/2 qd^T M qd", "[energy][crba]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-1.5, 1.5), rate(-4.0, 4.0);
  for (bool spatial : {false, true}) {
    WhipSpec w = whip::test::fitted_spec(6);
    w.spatial = spatial;
    w.node_radius = spatial ? 0.012 : 0.0;
    const Model model = build_model(w, spatial ? ArmKind::spatial : ArmKind::planar);
    Data data(model);
    const int n = model.nv;
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::VectorXd q(n), qd(n);
      for (int i = 0; i < n; ++i) {
        q[i] = angle(rng);
        qd[i] = rate(rng);
      }
      const double T = energy(model, data, q, qd).kinetic;
      const Eigen::MatrixXd M = crba(model, data, q);
      const double T_ref = 0.5 * qd.dot(M * qd);
      // Both are sums of n positive-ish terms rounded at eps; M's entries carry
      // O(n eps) error: 10 n eps relative.
      CAPTURE(spatial, trial, T, T_ref);
      REQUIRE(relative_difference(T, T_ref) <= 10.0 * n * kEps);
    }
  }
}

TEST_CASE("Gravity and spring energy of simple poses by hand", "[energy]") {
  const double g = 9.81;
  SECTION("planar two-node whip on a pivot") {
    WhipSpec w;
    w.mass = {0.3, 0.1};
    w.length = {0.5, 0.2};
    w.stiffness = {0.4, 0.2};
    w.damping = {0.0, 0.0};
    const Model model = build_model(w, ArmKind::none);
    Data data(model);
    Eigen::VectorXd q(2), qd = Eigen::VectorXd::Zero(2);
    q << 0.7, -1.9;
    // z1 = -l1 cos q1, z2 = z1 - l2 cos(q1 + q2); V = g sum m z.
    const double z1 = -0.5 * std::cos(0.7), z2 = z1 - 0.2 * std::cos(0.7 - 1.9);
    const Energy e = energy(model, data, q, qd);
    REQUIRE(e.gravity == Approx(g * (0.3 * z1 + 0.1 * z2)).epsilon(1e-14));
    REQUIRE(e.spring == Approx(0.5 * (0.4 * 0.7 * 0.7 + 0.2 * 1.9 * 1.9)).epsilon(1e-14));
    REQUIRE(e.kinetic == 0.0);
  }
  SECTION("planar arm and whip hanging straight down") {
    const ArmSpec arm;
    const Model model = build_model(WhipSpec::uniform(3, 0.1, 0.05, 0.2, 0.01), ArmKind::planar);
    Data data(model);
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nv);
    const double hand = arm.upper_length + arm.fore_length;
    double V = arm.upper_mass * -arm.upper_com + arm.fore_mass * -(arm.upper_length + arm.fore_com);
    for (int i = 1; i <= 3; ++i) V += 0.05 * -(hand + 0.1 * i);
    REQUIRE(energy(model, data, q, q).gravity == Approx(g * V).epsilon(1e-14));
  }
  SECTION("spatial node swung about x: the mass rises by l (1 - cos)") {
    WhipSpec w = WhipSpec::uniform(1, 0.4, 0.2, 0.3, 0.0);
    w.spatial = true;
    const Model model = build_model(w, ArmKind::none);
    Data data(model);
    Eigen::VectorXd q(2), qd = Eigen::VectorXd::Zero(2);
    q << 0.9, 0.0;  // x hinge only
    const Energy e = energy(model, data, q, qd);
    REQUIRE(e.gravity == Approx(-g * 0.2 * 0.4 * std::cos(0.9)).epsilon(1e-14));
    // Both hinges of the node carry k (spring energy 1/2 k qx^2 + 1/2 k qy^2).
    REQUIRE(e.spring == Approx(0.5 * 0.3 * 0.81).epsilon(1e-14));
  }
}
