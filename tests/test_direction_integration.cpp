// The direction chain in motion (issue 15): the same point-mass chain as
// hinge2 in other coordinates (acceptance 1), RK4's energy error at 4th order
// with and without springs (acceptance 2), and CVODE on its re-centred chart.
#include <cmath>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "direction_helpers.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/energy.hpp"
#include "integrators/simulation.hpp"

using namespace whip;
using whip::test::direction_state;
using whip::test::spatial_chain;

namespace {

SimulationResult run(const Model& model, IntegratorKind kind, double h, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& qd, double duration, double rate = 100.0) {
  IntegratorOptions o;
  o.kind = kind;
  o.dt = h;
  o.rtol = 1e-11;
  o.atol = 1e-12;
  Simulator sim(model, Inputs{}, o);
  SimulationOptions so;
  so.duration = duration;
  so.sample_rate = rate;
  SimulationResult r = sim.run(q, qd, so);
  INFO(r.message());
  REQUIRE(r.ok());
  return r;
}

double max_tip_difference(const Trajectory& a, const Trajectory& b) {
  REQUIRE(a.rows == b.rows);
  double e = 0.0;
  for (int r = 0; r < a.rows; ++r)
    e = std::max(e, (a.samples.row(r).segment<3>(a.col_tip()) - b.samples.row(r).segment<3>(b.col_tip())).norm());
  return e;
}

double max_energy_error(const Trajectory& t) {
  double e = 0.0;
  for (int r = 0; r < t.rows; ++r) e = std::max(e, std::abs(t.total_energy(r) - t.total_energy(0)));
  return e;
}

}  // namespace

TEST_CASE("direction chain = hinge2 chain: tips agree over 1 s to 1e-9 m (acceptance 1)", "[direction][integrators]") {
  const Model hinge = spatial_chain(5, 0.1, 0.1, 0.0, 0.0, 0.0, NodeJoint::hinge2);
  const Model direction = spatial_chain(5, 0.1, 0.1, 0.0, 0.0, 0.0, NodeJoint::direction);
  Eigen::VectorXd qh = Eigen::VectorXd::Zero(hinge.nv), qdh = Eigen::VectorXd::Zero(hinge.nv);
  qh[1] = 0.4;  // node 1's (0, -1, 0) hinge: the planar release angle
  for (bool out_of_plane : {false, true}) {
    if (out_of_plane) qdh[0] = 2.0;  // node 1's (1, 0, 0) hinge: the motion is 3-D
    Eigen::VectorXd q, qd;
    direction_state(hinge, qh, qdh, direction, q, qd);
    const SimulationResult a = run(hinge, IntegratorKind::rk4, 1e-5, qh, qdh, 1.0);
    const SimulationResult b = run(direction, IntegratorKind::rk4, 1e-5, q, qd, 1.0);
    const Trajectory& ta = a.trajectory;
    double spread = 0.0;  // how far out of the x-z plane the tip goes
    for (int r = 0; r < ta.rows; ++r) spread = std::max(spread, std::abs(ta.samples(r, ta.col_tip() + 1)));
    const double e = max_tip_difference(ta, b.trajectory);
    CAPTURE(out_of_plane, e, spread);
    REQUIRE((out_of_plane ? spread > 0.05 : spread == 0.0));
    REQUIRE(e <= 1e-9);
  }
}

TEST_CASE("direction chain: RK4's energy error falls at 4th order, springs counted (acceptance 2)",
          "[direction][integrators][energy]") {
  for (double k : {0.0, 0.5}) {
    for (double r : {0.0, 0.012}) {
      const Model model = spatial_chain(5, 0.1, 0.1, k, 0.0, r, NodeJoint::direction);
      Eigen::VectorXd q = neutral_configuration(model), qd = Eigen::VectorXd::Zero(model.nv);
      q.segment<4>(0) = direction_quaternion(Vec3(0.5, 0.2, -1.0).normalized());
      q.segment<4>(8) = Vec4(0.9, 0.1, -0.2, 0.3).normalized();  // node 3, with a twist
      qd[0] = 3.0;
      qd[3] = -2.0;
      double previous = 0.0;
      for (double h : {1e-3, 5e-4, 2.5e-4}) {
        const SimulationResult res = run(model, IntegratorKind::rk4, h, q, qd, 0.5, 200.0);
        const Trajectory& t = res.trajectory;
        const double err = max_energy_error(t);
        double spring = 0.0;
        for (int row = 0; row < t.rows; ++row) spring = std::max(spring, t.samples(row, t.col_spring()));
        CAPTURE(k, r, h, err, previous, spring);
        if (k > 0.0) {
          REQUIRE(spring > 0.01);  // the springs carry energy that the balance counts
        } else {
          REQUIRE(spring == 0.0);
        }
        if (previous > 0.0) {
          const double order = std::log2(previous / err);
          CAPTURE(order);
          // Measured: 3.87-4.82 from 1e-3 to 5e-4, 3.93-4.51 from 5e-4 to 2.5e-4.
          REQUIRE(order > 3.7);
          REQUIRE(order < 5.0);
        }
        previous = err;
      }
    }
  }
}

TEST_CASE("direction chain: CVODE on its re-centred chart follows RK4 through large swings",
          "[direction][integrators][cvode]") {
  const Model model = spatial_chain(3, 0.1, 0.1, 0.05, 0.0, 0.0, NodeJoint::direction);
  Eigen::VectorXd q = neutral_configuration(model), qd = Eigen::VectorXd::Zero(model.nv);
  q.segment<4>(0) = direction_quaternion(Vec3(std::sin(1.3), 0.0, -std::cos(1.3)));  // released at 1.3 rad:
  qd[0] = 1.5;  // swings past the chart's 2 rad turn, and out of the plane
  const SimulationResult rk = run(model, IntegratorKind::rk4, 1e-4, q, qd, 1.0);
  IntegratorOptions o;
  o.kind = IntegratorKind::cvode;
  o.rtol = 1e-11;
  o.atol = 1e-12;
  Simulator sim(model, Inputs{}, o);
  SimulationOptions so;
  so.sample_rate = 100.0;
  const SimulationResult cv = sim.run(q, qd, so);
  INFO(cv.message());
  REQUIRE(cv.ok());
  const double e = max_tip_difference(rk.trajectory, cv.trajectory);
  CAPTURE(e, cv.stats.chart_recentrings, cv.stats.steps);
  REQUIRE(cv.stats.chart_recentrings >= 1);
  REQUIRE(e < 1e-7);
  // Every recorded Q is a unit quaternion.
  const Trajectory& t = cv.trajectory;
  for (int row = 0; row < t.rows; ++row)
    REQUIRE(direction_norm_error(model, t.samples.row(row).segment(1, model.nq).transpose()) < 1e-12);
}
