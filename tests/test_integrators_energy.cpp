// Energy behaviour (thesis ch. 4), divergence detection, and the eq. 4.1 excitation.
#include <catch2/catch.hpp>
#include <Eigen/Eigenvalues>

#include "core/constants.hpp"
#include "dynamics/crba.hpp"
#include "integrator_fixture.hpp"

using namespace whip;
using namespace whip::test;

namespace {

// Release of the straight lossless chain from 0.3 rad (method 1, l = m = 0.1).
SimulationResult release(IntegratorKind kind, int nodes, double h, double duration) {
  const Model model = planar_chain(nodes, 0.1, 0.1, 0.0, 0.0);
  Simulator sim(model, {}, scheme_options(kind, h));
  SimulationOptions opt;
  opt.duration = duration;
  opt.sample_rate = 50.0;
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(nodes);
  q0[0] = 0.3;
  return sim.run(q0, Eigen::VectorXd::Zero(nodes), opt);
}

}  // namespace

TEST_CASE("symplectic: bounded energy error on a lossless chain; semi-implicit Euler drifts", "[integrators][energy]") {
  // N = 5, h = 1e-3, 40 s: the symplectic error stays at ~2e-8 of |E0| in both
  // halves; semi-implicit Euler's grows (~5e-4 then ~9e-4), as in figure 4-4.
  const SimulationResult sym = release(IntegratorKind::symplectic, 5, 1e-3, 40.0);
  const SimulationResult eul = release(IntegratorKind::semi_implicit_euler, 5, 1e-3, 40.0);
  REQUIRE(sym.ok());
  REQUIRE(eul.ok());
  const Trajectory& s = sym.trajectory;
  const Trajectory& e = eul.trajectory;
  const int half = s.rows / 2;
  const double s1 = max_energy_deviation(s, 0, 0, half), s2 = max_energy_deviation(s, 0, half, s.rows);
  const double e1 = max_energy_deviation(e, 0, 0, half), e2 = max_energy_deviation(e, 0, half, e.rows);
  CAPTURE(s1, s2, e1, e2);
  CHECK(s2 <= 1e-7);
  CHECK(s2 <= 1.5 * s1);   // not growing
  CHECK(e2 >= 1.3 * e1);   // growing
  CHECK(e1 >= 1e3 * s1);
}

TEST_CASE("semi-implicit Euler keeps a single pendulum's energy bounded", "[integrators][energy]") {
  const SimulationResult r = release(IntegratorKind::semi_implicit_euler, 1, 1e-3, 40.0);
  REQUIRE(r.ok());
  const Trajectory& tr = r.trajectory;
  const int half = tr.rows / 2;
  const double d1 = max_energy_deviation(tr, 0, 0, half), d2 = max_energy_deviation(tr, 0, half, tr.rows);
  CAPTURE(d1, d2);
  CHECK(d2 <= 1.05 * d1);
}

TEST_CASE("the explicit-damping ablation on the fitted whip is reported as divergence", "[integrators][energy]") {
  const Model model = fitted_whip();
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nv);
  q0[0] = 0.3;
  const Eigen::VectorXd qd0 = Eigen::VectorXd::Zero(model.nv);
  // Why: h max eig(M^-1 B) > 2, outside explicit Euler's stability interval.
  Data data(model);
  const Eigen::MatrixXd M = crba(model, data, q0);
  const Eigen::MatrixXd B = model.damping.asDiagonal();
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(B, M, Eigen::EigenvaluesOnly);
  const double h = 1e-4;
  CHECK(h * es.eigenvalues().maxCoeff() > 2.0);

  SimulationOptions opt;
  opt.duration = 2.0;
  opt.sample_rate = 500.0;
  IntegratorOptions o = scheme_options(IntegratorKind::semi_implicit_euler, h);
  o.explicit_damping = true;
  const SimulationResult bad = Simulator(model, {}, o).run(q0, qd0, opt);
  CAPTURE(bad.message());
  REQUIRE_FALSE(bad.ok());
  CHECK(bad.failure->cause == "energy balance");
  CHECK(bad.message().find("diverged at t = ") != std::string::npos);
  CHECK(bad.failure->time < 0.1);
  CHECK(bad.trajectory.rows < 1001);
  CHECK(bad.trajectory.samples.allFinite());  // only the samples before the divergence, no NaN

  o.explicit_damping = false;  // MuJoCo's implicit damping is stable there
  const SimulationResult good = Simulator(model, {}, o).run(q0, qd0, opt);
  CAPTURE(good.max_balance);
  CHECK(good.ok());
  CHECK(good.trajectory.rows == 1001);
  CHECK(good.max_balance <= 1e-3);
}

TEST_CASE("a step far too large diverges without recording a NaN", "[integrators][energy]") {
  const Model model = fitted_whip();
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nv);
  q0[0] = 0.3;
  SimulationOptions opt;
  opt.duration = 1.0;
  opt.sample_rate = 100.0;
  for (IntegratorKind kind : {IntegratorKind::rk4, IntegratorKind::semi_implicit_euler}) {
    IntegratorOptions o = scheme_options(kind, 1e-2);
    o.explicit_damping = true;
    const SimulationResult r = Simulator(model, {}, o).run(q0, Eigen::VectorXd::Zero(model.nv), opt);
    CAPTURE(to_string(kind), r.message());
    REQUIRE_FALSE(r.ok());
    CHECK(r.failure->cause != "singular");
    CHECK(r.trajectory.rows < 101);
    CHECK(r.trajectory.samples.allFinite());
  }
}

TEST_CASE("eq. 4.1 pivot excitation is exact, with one-sided accelerations at its ends", "[integrators]") {
  const double A = 0.02, t0 = 1.5, w = 0.1;
  const PivotExcitation p(A, t0, w);
  CHECK(p.position(t0 - 0.01).isZero());
  CHECK(p.position(t0 + w + 0.01).isZero());
  CHECK(p.position(t0 + 0.5 * w).x() == Approx(A).epsilon(1e-15));
  CHECK(std::abs(p.position(t0 + w).x()) <= 1e-17);
  const double k = 2.0 * pi / w;
  CHECK(p.acceleration(t0, -1).isZero());
  CHECK(p.acceleration(t0, +1).x() == Approx(0.5 * A * k * k).epsilon(1e-15));
  CHECK(p.acceleration(t0 + w, +1).isZero());
  CHECK(p.acceleration(t0 + w, -1).x() == Approx(0.5 * A * k * k).epsilon(1e-12));
  for (double t : {1.51, 1.53, 1.57}) {  // v = dp/dt, a = dv/dt (central differences)
    const double d = 1e-6;
    CHECK(p.velocity(t).x() == Approx((p.position(t + d).x() - p.position(t - d).x()) / (2 * d)).epsilon(1e-7));
    CHECK(p.acceleration(t).x() == Approx((p.velocity(t + d).x() - p.velocity(t - d).x()) / (2 * d)).epsilon(1e-6));
  }
  CHECK(p.breakpoints() == std::vector<double>{t0, t0 + w});
}

TEST_CASE("excited lossless chain: energy is constant after the excitation", "[integrators][energy]") {
  // Method 2 (l = 0.1, m = 0.02, k = 0.05) with CVODE: after t0 + w the inertial
  // energy stays at its value, and the excitation put energy in.
  const Model model = planar_chain(3, 0.1, 0.02, 0.05, 0.0);
  Inputs inputs;
  inputs.base = std::make_shared<PivotExcitation>(0.02, 0.5, 0.1);
  Simulator sim(model, inputs, scheme_options(IntegratorKind::cvode, 1e-3, 1e-10));
  SimulationOptions opt;
  opt.duration = 5.0;
  opt.sample_rate = 50.0;
  const SimulationResult r = sim.run(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3), opt);
  REQUIRE(r.ok());
  const Trajectory& tr = r.trajectory;
  const int after = 30;  // t = 0.6 = t0 + w at 50 samples a second
  REQUIRE(tr.t(after) == Approx(0.6));
  CAPTURE(r.max_balance);
  CHECK(tr.total_energy(after) - tr.total_energy(0) > 1e-5);
  CHECK(max_energy_deviation(tr, after, after, tr.rows) <= 1e-8);
  CHECK(r.max_balance <= 1e-8);
}
