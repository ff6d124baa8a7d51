// Checks every integrator passes (tests/integrator_fixture.hpp).
#include <catch2/catch.hpp>

#include "core/constants.hpp"
#include "dynamics/rnea.hpp"
#include "integrator_fixture.hpp"

using namespace whip;
using namespace whip::test;

TEST_CASE("every integrator: a chain hanging at rest stays at rest", "[integrators]") {
  const Scheme s = GENERATE(from_range(schemes()));
  for (bool spatial : {false, true}) {
    WhipSpec w = WhipSpec::uniform(3, 0.1, 0.05, 0.05, 0.01);
    w.spatial = spatial;
    w.node_radius = spatial ? default_spatial_node_radius : 0.0;
    const Model model = build_model(w, ArmKind::none);
    auto integ = make_integrator(model, {}, s.options);
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv);
    integ->reset(0.0, zero, zero);
    REQUIRE(integ->advance_to(0.5).ok());
    CAPTURE(s.label, spatial);
    CHECK(integ->q().cwiseAbs().maxCoeff() <= 1e-14);
    CHECK(integ->qd().cwiseAbs().maxCoeff() <= 1e-14);
    CHECK(std::abs(integ->work()) <= 1e-14);
  }
}

TEST_CASE("every integrator: output times are on the grid t0 + k h, or exact", "[integrators]") {
  const Scheme s = GENERATE(from_range(schemes(1e-3)));
  const Model model = planar_chain(2, 0.2, 0.1, 0.0, 0.0);
  auto integ = make_integrator(model, {}, s.options);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(2), qd0 = q0;
  q0[0] = 0.2;
  const double t0 = 0.3;
  integ->reset(t0, q0, qd0);
  for (double dt : {0.1234, 0.25, 0.0004, 0.7}) {
    const double target = integ->time() + dt;
    REQUIRE(integ->advance_to(target).ok());
    CAPTURE(s.label, target);
    if (integ->fixed_step()) {
      const long k = std::lround((target - t0) / 1e-3);
      CHECK(integ->time() == t0 + static_cast<double>(k) * 1e-3);  // k h, not an accumulated sum
    } else {
      CHECK(integ->time() == target);
    }
  }
}

TEST_CASE("every integrator: applied torques reach the joints (holding a posture)", "[integrators]") {
  const Scheme s = GENERATE(from_range(schemes()));
  WhipSpec w = WhipSpec::uniform(3, 0.1, 0.05, 0.05, 0.01);
  const Model model = build_model(w, ArmKind::planar);
  Data data(model);
  Eigen::VectorXd q0(model.nv);
  for (int i = 0; i < model.nv; ++i) q0[i] = 0.3 - 0.1 * i;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv);
  const Eigen::VectorXd hold = rnea(model, data, q0, zero, zero);  // gravity and springs
  Inputs inputs;
  inputs.torque = [hold](double, const VectorRef&, const VectorRef&, Eigen::Ref<Eigen::VectorXd> tau) { tau = hold; };
  auto integ = make_integrator(model, inputs, s.options);
  integ->reset(0.0, q0, zero);
  REQUIRE(integ->advance_to(1.0).ok());
  CAPTURE(s.label);
  CHECK((integ->q() - q0).cwiseAbs().maxCoeff() <= 1e-10);
  CHECK(integ->qd().cwiseAbs().maxCoeff() <= 1e-10);
}

TEST_CASE("every integrator: the energy balance closes with torques, damping and pivot motion", "[integrators]") {
  // E_rel(t) - E_rel(0) = int (tau.qd - qd^T B qd - a_base . P_rel) dt; the residual
  // relative to the energy scale is each scheme's own error, far below the 0.05 threshold.
  const Scheme s = GENERATE(from_range(schemes(1e-4)));
  const Model model = planar_chain(4, 0.1, 0.05, 0.05, 0.01);
  Inputs inputs;
  inputs.base = std::make_shared<PivotExcitation>(0.05, 0.1, 0.2);
  inputs.torque = [](double t, const VectorRef&, const VectorRef&, Eigen::Ref<Eigen::VectorXd> tau) {
    tau.setZero();
    tau[0] = 0.02 * std::sin(5.0 * t);
  };
  Simulator sim(model, inputs, s.options);
  SimulationOptions opt;
  opt.duration = 1.0;
  opt.sample_rate = 100.0;
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nv);
  q0[0] = 0.3;
  const SimulationResult r = sim.run(q0, Eigen::VectorXd::Zero(model.nv), opt);
  REQUIRE(r.ok());
  CAPTURE(s.label, r.max_balance);
  CHECK(r.trajectory.rows == 101);
  // Measured: Euler 7.8e-4, symplectic 1.7e-9, RK4 5e-13, CVODE 2e-10 (BDF) and 1e-11 (Adams).
  CHECK(r.max_balance <= (s.options.kind == IntegratorKind::semi_implicit_euler ? 3e-3 : 1e-7));
}

TEST_CASE("every integrator: reset starts a fresh, identical run", "[integrators]") {
  const Scheme s = GENERATE(from_range(schemes()));
  const Model model = planar_chain(3, 0.1, 0.1, 0.0, 0.0);
  Inputs inputs;
  inputs.base = std::make_shared<PivotExcitation>(0.02, 0.05, 0.1);
  auto integ = make_integrator(model, inputs, s.options);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(3), qd0 = q0;
  q0[0] = 0.3;
  Eigen::VectorXd first;
  for (int run = 0; run < 2; ++run) {
    integ->reset(0.0, q0, qd0);
    REQUIRE(integ->advance_to(0.3).ok());
    Eigen::VectorXd x(6);
    x << integ->q(), integ->qd();
    if (run == 0) first = x;
    CAPTURE(s.label);
    if (run == 1) CHECK(x == first);
  }
}

TEST_CASE("every integrator: a singular configuration is an error naming the joint", "[integrators]") {
  const Scheme s = GENERATE(from_range(schemes()));
  WhipSpec w = WhipSpec::uniform(2, 0.1, 0.05, 0.0, 0.0);
  w.spatial = true;
  w.node_radius = 0.0;  // ideal point masses: singular at a second hinge of pi/2
  const Model model = build_model(w, ArmKind::none);
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(model.nv);
  q0[1] = pi / 2;
  Simulator sim(model, {}, s.options);
  SimulationOptions opt;
  opt.duration = 0.1;
  const SimulationResult r = sim.run(q0, Eigen::VectorXd::Zero(model.nv), opt);
  CAPTURE(s.label, r.message());
  REQUIRE_FALSE(r.ok());
  CHECK(r.failure->cause == "singular");
  CHECK(r.message().find("t = 0.000000 s") != std::string::npos);
  CHECK(r.message().find("singular") != std::string::npos);
  CHECK(r.trajectory.rows == 1);  // only the (valid) initial state
}
