// A spatial whip (and arm) started in the x-z plane moves exactly like the
// planar model (issue test 6): the spatial and the planar representation of the
// passes agree.
#include <algorithm>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "core/builders.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/crba.hpp"
#include "numeric_helpers.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;

namespace {


double max_abs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

struct RandomState {
  Eigen::VectorXd q, qd, tau;
};

RandomState random_state(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-1.5, 1.5), rate(-4.0, 4.0), torque(-0.5, 0.5);
  RandomState s{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    s.q[i] = angle(rng);
    s.qd[i] = rate(rng);
    s.tau[i] = torque(rng);
  }
  return s;
}

}  // namespace

TEST_CASE("Spatial whip started in the x-z plane moves like the planar whip", "[planar][spatial][aba]") {
  std::mt19937 rng(6);
  for (double radius : {0.0, 0.012}) {
    for (ArmKind arm : {ArmKind::none, ArmKind::planar}) {
      const int nodes = 10;
      WhipSpec w = whip::test::fitted_spec(nodes);
      w.node_radius = radius;
      const Model planar = build_model(w, arm);
      w.spatial = true;
      const Model spatial = build_model(w, arm == ArmKind::none ? ArmKind::none : ArmKind::spatial);
      REQUIRE(planar.planar);
      REQUIRE_FALSE(spatial.planar);
      const int arm_p = planar.summary.arm_dof, arm_s = spatial.summary.arm_dof;
      REQUIRE(arm_p == (arm == ArmKind::none ? 0 : 2));
      REQUIRE(arm_s == (arm == ArmKind::none ? 0 : 4));
      REQUIRE(planar.nv == arm_p + nodes);
      REQUIRE(spatial.nv == arm_s + 2 * nodes);
      // Planar DOF -> spatial DOF. Arm: shoulder -> J1 (0), elbow -> 3 (J2 = J3 = 0).
      // Whip: node i -> its (0, -1, 0) hinge, first_whip_joint + 2 i + 1; the
      // (1, 0, 0) hinges (first_whip_joint + 2 i) stay at zero angle and rate.
      std::vector<int> map;
      if (arm != ArmKind::none) map = {0, 3};
      for (int i = 0; i < nodes; ++i) map.push_back(spatial.summary.first_whip_joint + 2 * i + 1);
      REQUIRE(planar.summary.first_whip_joint == arm_p);
      for (int i = 0; i < nodes; ++i) REQUIRE(spatial.joint_names[map[arm_p + i]] == "node " + std::to_string(i + 1) + " y");

      std::vector<int> out;  // the out-of-plane DOFs: J2, J3 and the x hinges
      for (int j = 0; j < spatial.nv; ++j)
        if (std::find(map.begin(), map.end(), j) == map.end()) out.push_back(j);
      REQUIRE(static_cast<int>(out.size()) == spatial.nv - planar.nv);

      Data dp(planar), ds(spatial);
      for (int trial = 0; trial < 30; ++trial) {
        const RandomState s = random_state(planar.nv, rng);
        Eigen::VectorXd q = Eigen::VectorXd::Zero(spatial.nv), qd = q, tau = q;
        for (int i = 0; i < planar.nv; ++i) {
          q[map[i]] = s.q[i];
          qd[map[i]] = s.qd[i];
          tau[map[i]] = s.tau[i];
        }
        // In the plane the mass matrix is block diagonal: the in-plane block is
        // the planar model's M, the coupling to the out-of-plane DOFs vanishes.
        const Eigen::MatrixXd Mp = crba(planar, dp, s.q);
        const Eigen::MatrixXd Ms = crba(spatial, ds, q);
        const double m_tol = 10.0 * spatial.nv * kEps * Ms.cwiseAbs().maxCoeff();  // O(n) roundings
        CAPTURE(radius, static_cast<int>(arm), trial);
        REQUIRE((Ms(map, map) - Mp).cwiseAbs().maxCoeff() <= m_tol);
        REQUIRE(Ms(map, out).cwiseAbs().maxCoeff() <= m_tol);

        REQUIRE(aba(planar, dp, s.q, s.qd, s.tau) == Status::ok);
        REQUIRE(aba(spatial, ds, q, qd, tau) == Status::ok);
        const double scale = std::max(1.0, max_abs(dp.qdd));
        // In-plane: the same solve with the planar block, 10 n eps cond(M_planar).
        const double tol_in = 10.0 * spatial.nv * kEps * condition_number(Mp) * scale;
        // Out-of-plane: the exact answer is 0 (zero torque, spring and damper
        // terms, and in-plane gravity and velocity products have no moment about
        // an in-plane axis), so what comes out is M_oo^-1 applied to round-off of
        // size 10 n eps max|M| |qdd|.
        const Eigen::MatrixXd Moo = Ms(out, out);
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Moo, Eigen::EigenvaluesOnly);
        const double tol_out = 10.0 * spatial.nv * kEps * Ms.cwiseAbs().maxCoeff() / es.eigenvalues().minCoeff() * scale;
        Eigen::VectorXd mapped(planar.nv);
        for (int i = 0; i < planar.nv; ++i) mapped[i] = ds.qdd[map[i]];
        const Eigen::VectorXd out_of_plane = ds.qdd(out);
        CAPTURE(max_abs(mapped - dp.qdd), tol_in, max_abs(out_of_plane), tol_out);
        REQUIRE(max_abs(mapped - dp.qdd) <= tol_in);
        REQUIRE(max_abs(out_of_plane) <= tol_out);
      }
    }
  }
}
