// Test 1: ABA against CRBA + RNEA on random states, and RNEA(ABA) = tau.
#include <random>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "core/builders.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/rnea.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;

namespace {

struct Case {
  int nodes;
  bool spatial;
  ArmKind arm;
};

Model make_model(const Case& c) {
  WhipSpec w = whip::test::fitted_spec(c.nodes);
  w.spatial = c.spatial;
  w.node_radius = c.spatial ? default_spatial_node_radius : 0.0;
  return build_model(w, c.arm);
}

}  // namespace

TEST_CASE("ABA agrees with CRBA and RNEA on random states", "[aba][crba][rnea]") {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> angle(-1.0, 1.0), rate(-3.0, 3.0), torque(-0.5, 0.5);
  for (int nodes : {1, 2, 5, 25, 50}) {
    for (bool spatial : {false, true}) {
      for (ArmKind arm : {ArmKind::none, spatial ? ArmKind::spatial : ArmKind::planar}) {
        const Model model = make_model({nodes, spatial, arm});
        Data data(model);
        const int n = model.nv;
        CAPTURE(nodes, spatial, static_cast<int>(arm), n);
        double worst = 0.0;
        for (int trial = 0; trial < 100; ++trial) {
          Eigen::VectorXd q(n), qd(n), tau(n);
          for (int i = 0; i < n; ++i) {
            q[i] = angle(rng);
            qd[i] = rate(rng);
            tau[i] = torque(rng);
          }
          REQUIRE(aba(model, data, q, qd, tau) == Status::ok);
          const Eigen::VectorXd qdd = data.qdd;
          const Eigen::MatrixXd M = crba(model, data, q);
          const Eigen::VectorXd h = bias_torques(model, data, q, qd);
          const Eigen::LDLT<Eigen::MatrixXd> ldlt(M);
          const Eigen::VectorXd qdd_ref = ldlt.solve(tau - h);
          // cond(M) bounds the relative error of the reference solve: eps * cond * scale.
          Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M, Eigen::EigenvaluesOnly);
          const double cond = es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
          const double tol = 1e-15 * 10.0 * n * cond;
          const double err = (qdd - qdd_ref).cwiseAbs().maxCoeff() / std::max(1.0, qdd_ref.cwiseAbs().maxCoeff());
          worst = std::max(worst, err / tol);
          REQUIRE(err <= tol);
          const Eigen::VectorXd tau_back = rnea(model, data, q, qd, qdd);
          const double tau_scale = std::max(1.0, tau.cwiseAbs().maxCoeff() + h.cwiseAbs().maxCoeff());
          REQUIRE((tau_back - tau).cwiseAbs().maxCoeff() <= 1e-13 * n * tau_scale);
        }
      }
    }
  }
}
