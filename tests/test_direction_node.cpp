// The direction node (issue 15): its geometry against finite differences, the
// twist's invariance, the passes against each other, the linear modes against
// the hinge2 chain's (acceptance 3), its one singular state (acceptance 5),
// and what refuses it.
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "core/error.hpp"
#include "direction_helpers.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/linearization.hpp"
#include "dynamics/rnea.hpp"
#include "integrators/integrator.hpp"

using namespace whip;
using whip::test::direction_state;
using whip::test::spatial_chain;

namespace {

Mat3 rotation_of(const Vec4& Q) {
  DirectionScratch ds;
  direction_calc(Q.data(), ds);
  return ds.E.transpose();
}

Vec4 random_quaternion(std::mt19937& rng, double spread) {
  std::uniform_real_distribution<double> u(-spread, spread);
  return Vec4(1.0, u(rng), u(rng), u(rng)).normalized();
}

// Random node rotations, each with a twist about its link.
Eigen::VectorXd random_direction_state(const Model& model, std::mt19937& rng) {
  Eigen::VectorXd q = neutral_configuration(model);
  for (int i = 0; i < model.nv; ++i)
    if (is_direction_first(model, i)) q.segment<4>(model.joint[i].iq) = random_quaternion(rng, 0.4);
  return q;
}

}  // namespace

TEST_CASE("direction node: R(Q) turns the parent's link to d; (u1, -u2, 0) is its body angular velocity",
          "[direction]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Vec4 Q = Vec4(u(rng), u(rng), u(rng), u(rng)).normalized();
    const double u1 = u(rng), u2 = u(rng);
    DirectionScratch ds;
    direction_calc(Q.data(), ds);
    const Mat3 R = ds.E.transpose();
    REQUIRE((R * Vec3(0, 0, -1) - ds.d).norm() < 1e-14);
    REQUIRE((link_direction(Q.data()) - ds.d).norm() < 1e-14);
    REQUIRE((R.transpose() * R - Mat3::Identity()).norm() < 1e-14);
    REQUIRE(R.determinant() == Approx(1.0).margin(1e-14));
    direction_angle_terms(ds);
    REQUIRE(std::cos(ds.theta) == Approx(-ds.d.z()).margin(1e-14));
    REQUIRE(ds.theta_over_sin * std::sin(ds.theta) == Approx(ds.theta).margin(1e-14));
    // Central differences of R(Q(t)) along the exact step give [omega_b]x = R^T R'.
    const double h = 1e-6;
    const Vec4 plus = direction_step(Q.data(), u1, u2, h), minus = direction_step(Q.data(), u1, u2, -h);
    const Mat3 W = R.transpose() * (rotation_of(plus) - rotation_of(minus)) / (2 * h);
    const Vec3 omega(W(2, 1), W(0, 2), W(1, 0));
    CAPTURE(Q.transpose(), omega.transpose());
    REQUIRE((omega - Vec3(u1, -u2, 0.0)).norm() < 1e-8);
    REQUIRE((direction_rate(Q.data(), u1, u2) - (plus - minus) / (2 * h)).norm() < 1e-8);
    // The smallest turn to a direction: it reaches d and has no twist (no z part).
    const Vec4 P = direction_quaternion(ds.d);
    REQUIRE((link_direction(P.data()) - ds.d).norm() < 1e-14);
    REQUIRE(P[3] == 0.0);
  }
  // The half turn at theta = pi.
  const Vec4 P = direction_quaternion(Vec3(0.0, 0.0, 1.0));
  REQUIRE((link_direction(P.data()) - Vec3(0.0, 0.0, 1.0)).norm() < 1e-15);
}

TEST_CASE("direction node: the twist about the link changes no physics", "[direction][twist]") {
  // Node 2 twisted by alpha about its link, node 3's rotation turned back by alpha (the same
  // world frame), node 2's rates turned with its frame: the same chain in the same state.
  for (double r : {0.0, 0.012}) {
    const Model model = spatial_chain(4, 0.1, 0.1, 0.3, 0.05, r, NodeJoint::direction);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> rate(-3.0, 3.0);
    Data data(model);
    const Eigen::VectorXd q = random_direction_state(model, rng);
    Eigen::VectorXd qd(model.nv);
    for (int i = 0; i < model.nv; ++i) qd[i] = rate(rng);
    const Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nv);
    REQUIRE(aba(model, data, q, qd, tau) == Status::ok);
    const Eigen::VectorXd qdd = data.qdd;
    const Energy e = energy(model, data, q, qd);
    const Vec3 tip = tip_position(model, data);
    const double alpha = 0.7, c = std::cos(alpha), s = std::sin(alpha);
    const Vec4 twist(std::cos(alpha / 2), 0.0, 0.0, std::sin(alpha / 2)), back(twist[0], 0.0, 0.0, -twist[3]);
    const int n2 = model.summary.node_bodies[1] - 1, n3 = model.summary.node_bodies[2] - 1;
    Eigen::VectorXd qt = q, qdt = qd;
    qt.segment<4>(model.joint[n2].iq) = quaternion_product(q.segment<4>(model.joint[n2].iq), twist);
    qt.segment<4>(model.joint[n3].iq) = quaternion_product(back, q.segment<4>(model.joint[n3].iq));
    // w_b' = Rz(-alpha) w_b with w_b = (u1, -u2, 0).
    const auto turn = [&](const Eigen::VectorXd& x, int i, Eigen::VectorXd& out) {
      const double wx = x[i], wy = -x[i + 1];
      out[i] = c * wx + s * wy;
      out[i + 1] = -(-s * wx + c * wy);
    };
    turn(qd, n2, qdt);
    REQUIRE(aba(model, data, qt, qdt, tau) == Status::ok);
    Eigen::VectorXd expected = qdd;
    turn(qdd, n2, expected);
    const Energy et = energy(model, data, qt, qdt);
    CAPTURE(r);
    REQUIRE((tip_position(model, data) - tip).norm() < 1e-15);
    REQUIRE(et.kinetic == Approx(e.kinetic).epsilon(1e-13));
    REQUIRE(et.spring == Approx(e.spring).epsilon(1e-13));
    REQUIRE((data.qdd - expected).norm() < 1e-10 * (1.0 + expected.norm()));
  }
}

TEST_CASE("direction node: the spring is the gradient of 1/2 k theta^2", "[direction][energy]") {
  const Model model = spatial_chain(3, 0.1, 0.1, 0.7, 0.0, 0.0, NodeJoint::direction);
  std::mt19937 rng(3);
  Data data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_direction_state(model, rng);
    // tau = rnea(q, 0, 0) = gravity + spring gradient; the spring part alone is
    // the difference with the k = 0 model, which has the same gravity.
    const Model free = spatial_chain(3, 0.1, 0.1, 0.0, 0.0, 0.0, NodeJoint::direction);
    Data free_data(free);
    const Eigen::VectorXd spring = rnea(model, data, q, zero, zero) - rnea(free, free_data, q, zero, zero);
    for (int j = 0; j < model.nv; ++j) {
      const double h = 1e-6;
      Eigen::VectorXd qp = q, qm = q;
      integrate_configuration(model, qp, Eigen::VectorXd::Unit(model.nv, j), h);
      integrate_configuration(model, qm, Eigen::VectorXd::Unit(model.nv, j), -h);
      const double dV = (spring_energy(model, qp) - spring_energy(model, qm)) / (2 * h);
      CAPTURE(trial, j, dV, spring[j]);
      REQUIRE(std::abs(dV - spring[j]) < 1e-8);
    }
  }
}

TEST_CASE("direction node: ABA, RNEA and CRBA agree (r = 0 and 0.012)", "[direction][aba][crba]") {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> rate(-3.0, 3.0);
  for (double r : {0.0, 0.012}) {
    const Model model = spatial_chain(6, 0.1, 0.1, 0.3, 0.05, r, NodeJoint::direction);
    REQUIRE(model.nv == 12);
    REQUIRE(model.nq == 24);
    Data data(model);
    for (int trial = 0; trial < 5; ++trial) {
      const Eigen::VectorXd q = random_direction_state(model, rng);
      Eigen::VectorXd qd(model.nv), tau(model.nv);
      for (int i = 0; i < model.nv; ++i) {
        qd[i] = rate(rng);
        tau[i] = 0.01 * rate(rng);
      }
      REQUIRE(aba(model, data, q, qd, tau) == Status::ok);
      const Eigen::VectorXd qdd = data.qdd;
      const Eigen::VectorXd back = rnea(model, data, q, qd, qdd);
      const Eigen::MatrixXd M = crba(model, data, q);
      const Eigen::VectorXd bias = bias_torques(model, data, q, qd);
      CAPTURE(r, trial);
      REQUIRE((back - tau).norm() < 1e-10);
      REQUIRE((M * qdd + bias - tau).norm() < 1e-10);
      REQUIRE((M - M.transpose()).norm() < 1e-14);
      // The kinetic energy of the velocity pass is 1/2 qd^T M qd.
      REQUIRE(energy(model, data, q, qd).kinetic == Approx(0.5 * qd.dot(M * qd)).epsilon(1e-12));
    }
  }
}

TEST_CASE("direction chain: linear modes about the hanging rest equal hinge2's to 1e-10 (acceptance 3)",
          "[direction][linear][modes]") {
  for (double b : {0.0, 0.092}) {
    const Model hinge = spatial_chain(10, 0.072, 0.012, 0.242, b, 0.0, NodeJoint::hinge2);
    const Model direction = spatial_chain(10, 0.072, 0.012, 0.242, b, 0.0, NodeJoint::direction);
    const ModalAnalysis mh = modal_analysis(linearize_engine(hinge));
    const ModalAnalysis md = modal_analysis(linearize_engine(direction));
    REQUIRE(mh.modes.size() == md.modes.size());
    REQUIRE(mh.real_eigenvalues.size() == md.real_eigenvalues.size());
    REQUIRE(mh.modes.size() + mh.real_eigenvalues.size() / 2 >= 10);
    for (std::size_t k = 0; k < mh.modes.size(); ++k) {
      const std::complex<double> a = mh.modes[k].eigenvalue, c = md.modes[k].eigenvalue;
      CAPTURE(b, k, a, c);
      REQUIRE(std::abs(a - c) <= 1e-10 * std::abs(a));
    }
    for (std::size_t k = 0; k < mh.real_eigenvalues.size(); ++k) {
      const double a = mh.real_eigenvalues[k], c = md.real_eigenvalues[k];
      CAPTURE(b, k, a, c);
      REQUIRE(std::abs(a - c) <= 1e-10 * std::abs(a));
    }
  }
}

TEST_CASE("direction node: theta -> pi is singular and names the node (acceptance 5)", "[direction][singularity]") {
  const Model model = spatial_chain(4, 0.1, 0.1, 0.1, 0.0, 0.0, NodeJoint::direction);
  Data data(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model.nv);
  const int first3 = model.summary.node_bodies[2] - 1;  // node 3's first body
  for (double eps : {1e-3, 1e-4, 1e-6, 1e-8, 0.0}) {
    Eigen::VectorXd q = neutral_configuration(model);
    q.segment<4>(model.joint[first3].iq) = direction_quaternion(Vec3(std::sin(eps), 0.0, std::cos(eps)));  // pi - eps
    const Status s = aba(model, data, q, zero, zero);
    CAPTURE(eps);
    if (eps >= 1e-4) {
      REQUIRE(s == Status::ok);  // theta = pi - 1e-4 is still a regular state
      REQUIRE(data.qdd.allFinite());
    } else {
      REQUIRE(s == Status::singular);
      REQUIRE(model.joint_names[data.singular_joint].rfind("node 3", 0) == 0);
    }
  }
  // Through an integrator the failure is a message naming the node.
  Eigen::VectorXd q = neutral_configuration(model);
  q.segment<4>(model.joint[first3].iq) = Vec4(0.0, 1.0, 0.0, 0.0);  // the half turn about x: theta = pi
  IntegratorOptions o;
  o.kind = IntegratorKind::rk4;
  auto integ = make_integrator(model, Inputs{}, o);
  integ->reset(0.0, q, zero);
  const StepStatus st = integ->advance_to(1e-3);
  REQUIRE(st.code == StepCode::singular);
  CAPTURE(st.message);
  REQUIRE(st.message.find("node 3") != std::string::npos);
}

TEST_CASE("direction node: an unsprung node (the free handle) has no singular state", "[direction][singularity]") {
  // k = 0: no spring axis to lose, and Q is regular at every turn, theta = pi included.
  const Model model = spatial_chain(4, 0.1, 0.1, 0.0, 0.0, 0.012, NodeJoint::direction);
  Data data(model);
  const int first3 = model.summary.node_bodies[2] - 1;
  for (double eps : {1e-3, 1e-8, 0.0}) {
    Eigen::VectorXd q = neutral_configuration(model), qd = Eigen::VectorXd::Constant(model.nv, 0.5);
    q.segment<4>(model.joint[first3].iq) = direction_quaternion(Vec3(std::sin(eps), 0.0, std::cos(eps)));
    CAPTURE(eps);
    REQUIRE(aba(model, data, q, qd, Eigen::VectorXd::Zero(model.nv)) == Status::ok);
    REQUIRE(data.qdd.allFinite());
    const Eigen::VectorXd back = rnea(model, data, q, qd, data.qdd);
    REQUIRE(back.norm() < 1e-10);
  }
}

TEST_CASE("direction node: symplectic refuses it with an InputError naming the reason", "[direction][integrators]") {
  const Model model = spatial_chain(3, 0.1, 0.1, 0.1, 0.0, 0.0, NodeJoint::direction);
  IntegratorOptions o;
  o.kind = IntegratorKind::symplectic;
  try {
    (void)make_integrator(model, Inputs{}, o);
    FAIL("symplectic accepted a direction-node model");
  } catch (const InputError& e) {
    const std::string what = e.what();
    CAPTURE(what);
    REQUIRE(what.find("direction node") != std::string::npos);
    REQUIRE(what.find("--") == std::string::npos);
  }
  // A planar whip has no direction nodes to offer.
  WhipSpec planar = WhipSpec::uniform(3, 0.1, 0.1, 0.1, 0.0);
  planar.node_joint = NodeJoint::direction;
  REQUIRE_THROWS_AS(build_model(planar, ArmKind::none), InputError);
}
