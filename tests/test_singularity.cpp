// The spatial handle's gimbal singularity: node 1's (0, -1, 0) hinge at pi/2
// lays a straight whip along the (1, 0, 0) hinge axis, so that hinge moves no
// point mass. With spheres (r > 0) ABA stays accurate near it; with point
// masses (r = 0) ABA reports the singular pivot.
#include <cmath>
#include <limits>
#include <random>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "core/builders.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/rnea.hpp"
#include "numeric_helpers.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;

namespace {

constexpr double kHalfPi = 1.57079632679489661923;

Model fitted_spatial(double radius) {
  WhipSpec w = whip::test::fitted_spec(25);
  w.spatial = true;
  w.node_radius = radius;
  return build_model(w, ArmKind::spatial);
}

// The handle is node 1: its (1, 0, 0) hinge is the first whip joint, its
// (0, -1, 0) hinge the next one.
void check_handle_joints(const Model& model) {
  REQUIRE(model.summary.arm_dof == 4);
  REQUIRE(model.summary.first_whip_joint == 4);
  REQUIRE(model.nv == 4 + 2 * 25);
  REQUIRE(model.joint_names[4] == "node 1 x");
  REQUIRE(model.axis[4] == Vec3(1.0, 0.0, 0.0));
  REQUIRE(model.joint_names[5] == "node 1 y");
  REQUIRE(model.axis[5] == Vec3(0.0, -1.0, 0.0));
}

}  // namespace

TEST_CASE("Near the handle singularity ABA agrees with CRBA (r = 0.012)", "[singularity][aba][crba]") {
  const Model model = fitted_spatial(0.012);
  check_handle_joints(model);
  const int n = model.nv, handle_y = model.summary.first_whip_joint + 1;
  Data data(model);
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> rate(-2.0, 2.0), torque(-0.2, 0.2);
  for (double offset : {-1e-3, 0.0, 1e-3}) {
    for (int trial = 0; trial < 10; ++trial) {
      // Straight whip (every other angle zero), random rates and torques.
      Eigen::VectorXd q = Eigen::VectorXd::Zero(n), qd(n), tau(n);
      q[handle_y] = kHalfPi + offset;
      for (int i = 0; i < n; ++i) {
        qd[i] = rate(rng);
        tau[i] = torque(rng);
      }
      REQUIRE(aba(model, data, q, qd, tau) == Status::ok);
      const Eigen::VectorXd qdd = data.qdd;
      const Eigen::MatrixXd M = crba(model, data, q);
      const Eigen::VectorXd h = bias_torques(model, data, q, qd);
      const Eigen::VectorXd qdd_ref = M.ldlt().solve(tau - h);
      const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M, Eigen::EigenvaluesOnly);
      const double cond = es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
      // Both solves are backward stable: relative error <= c n eps cond(M); c = 10.
      const double tol = 10.0 * n * kEps * cond;
      const double err = (qdd - qdd_ref).cwiseAbs().maxCoeff() / std::max(1.0, qdd_ref.cwiseAbs().maxCoeff());
      CAPTURE(offset, trial, cond, err, tol);
      REQUIRE(cond > 1e3);  // really near-singular: the sphere inertia alone resists the x hinge
      REQUIRE(err <= tol);
    }
  }
}

TEST_CASE("At the handle singularity with point masses ABA reports it (r = 0)", "[singularity][aba]") {
  const Model model = fitted_spatial(0.0);
  check_handle_joints(model);
  const int n = model.nv, handle_x = model.summary.first_whip_joint, handle_y = handle_x + 1;
  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n), qd = Eigen::VectorXd::Constant(n, 0.5), tau = Eigen::VectorXd::Zero(n);
  q[handle_y] = kHalfPi;
  REQUIRE(aba(model, data, q, qd, tau) == Status::singular);
  // Every mass lies on the (1, 0, 0) axis of node 1's first hinge: that pivot vanishes.
  REQUIRE(data.singular_joint == handle_x);
  REQUIRE(model.joint_names[static_cast<std::size_t>(data.singular_joint)] == "node 1 x");
  // The same call away from the singularity succeeds and clears the flag.
  q[handle_y] = 0.3;
  REQUIRE(aba(model, data, q, qd, tau) == Status::ok);
  REQUIRE(data.singular_joint == -1);
}
