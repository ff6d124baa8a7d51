// The stages of Data (core/data.hpp, issue 32 item 4): position then velocity
// kinematics once per state, stamped, so a reader never sees a stale one; the
// run loop's stages feed the balance check and the recorder.
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "core/builders.hpp"
#include "core/error.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/joint_traits.hpp"
#include "dynamics/kinematics.hpp"
#include "integrators/run_loop.hpp"
#include "integrators/simulation.hpp"

using namespace whip;

namespace {

Model spatial_whip() {
  WhipSpec w = WhipSpec::uniform(5, 0.1, 0.05, 0.05, 0.01);
  w.spatial = true;
  return build_model(w, ArmKind::spatial);
}

Eigen::VectorXd random_vector(int n, unsigned seed, double scale) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

}  // namespace

TEST_CASE("stages: the stamp says which stage is valid for which state", "[stages]") {
  const Model model = spatial_whip();
  Data data(model);
  const Eigen::VectorXd q = random_vector(model.nq, 1, 0.8), qd = random_vector(model.nv, 2, 2.0);
  CHECK(data.stage == Stage::none);
  CHECK_THROWS_AS(velocity_stage(model, data, qd, 7), InputError);  // no position stage yet
  position_stage(model, data, q, 7);
  CHECK(data.holds(Stage::position, 7));
  CHECK_FALSE(data.holds(Stage::velocity, 7));
  CHECK_FALSE(data.holds(Stage::position, 8));
  CHECK_THROWS_AS(stage_energy(model, data, q, 7), InputError);  // the velocity stage is missing
  CHECK_THROWS_AS(velocity_stage(model, data, qd, 8), InputError);  // the position stage is another state's
  velocity_stage(model, data, qd, 7);
  CHECK(data.holds(Stage::velocity, 7));
  CHECK(data.holds(Stage::position, 7));
  CHECK_THROWS_AS(stage_energy(model, data, q, 8), InputError);  // stale for state 8

  // The stages' energy is energy() to the bit: the same kinematics, the same sums.
  Data other(model);
  const Energy a = stage_energy(model, data, q, 7), b = energy(model, other, q, qd);
  CHECK(a.kinetic == b.kinetic);
  CHECK(a.gravity == b.gravity);
  CHECK(a.spring == b.spring);
  CHECK((tip_position(model, data) - tip_position(model, other)).norm() == 0.0);

  // Any unstamped kinematics marks the Data as of no particular state.
  forward_kinematics(model, data, q);
  CHECK_FALSE(data.holds(Stage::position, 7));
  CHECK(data.holds(Stage::position, Data::unnamed_state));
  forward_kinematics_prefix(model, data, q, 2);
  CHECK(data.stage == Stage::none);
}

TEST_CASE("stages: the run loop fills them once per state and follows the integrator", "[stages]") {
  const Model model = spatial_whip();
  IntegratorOptions options;
  auto integ = make_integrator(model, Inputs{}, options);
  RunLoop loop(*integ, options.divergence);
  const Eigen::VectorXd q0 = random_vector(model.nq, 3, 0.5);
  REQUIRE(loop.start(0.0, q0, Eigen::VectorXd::Zero(model.nv)));
  const std::uint64_t s0 = integ->state_id();
  CHECK(loop.stages().holds(Stage::velocity, s0));  // the start's balance filled them
  REQUIRE(loop.advance_to(1e-4));
  CHECK(integ->state_id() != s0);
  const Data& d = loop.stages();
  CHECK(d.holds(Stage::velocity, integ->state_id()));
  Data fresh(model);
  forward_kinematics(model, fresh, integ->q());
  CHECK((tip_position(model, d) - tip_position(model, fresh)).norm() == 0.0);
}

TEST_CASE("stages: the recorder's inertial energy from the pivot-frame stages", "[stages]") {
  // T = T_rel + v_b . P_rel + M |v_b|^2 / 2 against energy() with the base velocity.
  const Model model = spatial_whip();
  Inputs inputs;
  const auto base = std::make_shared<PivotExcitation>(0.05, 0.0, 0.2);
  inputs.base = base;
  IntegratorOptions io;
  Simulator sim(model, inputs, io);
  SimulationOptions opt;
  opt.duration = 0.1;
  opt.sample_rate = 100.0;
  const SimulationResult r = sim.run(random_vector(model.nq, 4, 0.3), Eigen::VectorXd::Zero(model.nv), opt);
  REQUIRE(r.ok());
  const Trajectory& tr = r.trajectory;
  Data data(model);
  for (int row = 1; row < tr.rows; ++row) {
    const Eigen::VectorXd q = tr.samples.row(row).segment(1, tr.nq).transpose();
    const Eigen::VectorXd qd = tr.samples.row(row).segment(1 + tr.nq, tr.nv).transpose();
    const Energy e = energy(model, data, q, qd, base->velocity(tr.t(row)));
    CAPTURE(row);
    CHECK(std::abs(tr.samples(row, tr.col_kinetic()) - e.kinetic) <= 1e-12 * std::max(1.0, e.kinetic));
  }
}

TEST_CASE("stages: cos_sin is std::cos and std::sin to the bit", "[stages]") {
  std::mt19937_64 rng(11);
  long mismatches = 0;
  for (const double range : {1e-3, 1.0, 10.0, 1e5}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int i = 0; i < 200000; ++i) {
      const double x = u(rng);
      double c = 0.0, s = 0.0;
      joints::cos_sin(x, c, s);
      const double c2 = std::cos(x), s2 = std::sin(x);
      if (std::memcmp(&c, &c2, sizeof c) != 0 || std::memcmp(&s, &s2, sizeof s) != 0) ++mismatches;
    }
  }
  CHECK(mismatches == 0);
}
