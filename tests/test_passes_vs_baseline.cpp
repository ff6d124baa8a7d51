// The joint-traits passes (dynamics/aba.cpp, rnea.cpp, crba.cpp, momentum.cpp)
// against the general 6-D baseline (apps/bench/baseline.cpp, the algorithms as
// they were before the passes) on every model the tests build: planar and
// spatial, uniform and tapered, with and without the arm, and a spatial model
// with one general-axis hinge; with armature and a pivot acceleration.
#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "apps/bench/baseline.hpp"
#include "core/builders.hpp"
#include "core/error.hpp"
#include "core/model_builder.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/momentum.hpp"
#include "dynamics/rnea.hpp"
#include "numeric_helpers.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;

namespace {

WhipSpec tapered(int nodes, bool spatial) {
  WhipSpec w;
  for (int i = 0; i < nodes; ++i) {
    w.mass.push_back(0.05 / (1.0 + i));
    w.length.push_back(0.12 - 0.01 * i);
    w.stiffness.push_back(0.3 / (1.0 + i));
    w.damping.push_back(0.02 / (1.0 + i));
  }
  w.spatial = spatial;
  w.node_radius = spatial ? 0.02 : 0.01;  // rotational inertia in the bodies
  return w;
}

WhipSpec fitted(bool spatial) {
  WhipSpec w = whip::test::fitted_spec(25);
  w.spatial = spatial;
  w.node_radius = spatial ? default_spatial_node_radius : 0.0;
  return w;
}

struct NamedModel {
  std::string name;
  Model model;
};

std::vector<NamedModel> test_models() {
  std::vector<NamedModel> out;
  for (bool spatial : {false, true})
    for (ArmKind arm : {ArmKind::none, spatial ? ArmKind::spatial : ArmKind::planar}) {
      const std::string tag = std::string(spatial ? "spatial" : "planar") + (arm == ArmKind::none ? "" : " + arm");
      out.push_back({"fitted " + tag, build_model(fitted(spatial), arm)});
      out.push_back({"tapered " + tag, build_model(tapered(spatial ? 7 : 8, spatial), arm)});
    }
  // The spatial arm and whip with J2 tilted off the coordinate axes: one general hinge.
  ModelBuilder b(build_model(tapered(7, true), ArmKind::spatial));
  b.set_axis(1, Vec3(-std::cos(0.3), 0.0, std::sin(0.3)));
  out.push_back({"tapered spatial + arm, J2 general", b.build()});
  return out;
}

double max_abs(const Eigen::VectorXd& v) { return v.cwiseAbs().maxCoeff(); }

}  // namespace

TEST_CASE("The models cover every representation and joint kind", "[passes]") {
  const std::vector<NamedModel> models = test_models();
  int planar = 0, axis_only = 0, with_general = 0;
  for (const NamedModel& m : models) {
    planar += m.model.planar;
    axis_only += !m.model.planar && m.model.axis_aligned;
    with_general += m.model.general_joints > 0;
  }
  REQUIRE(planar == 4);
  REQUIRE(axis_only == 4);
  REQUIRE(with_general == 1);
  const Model& g = models.back().model;
  REQUIRE(g.joint[1].kind == JointKind::general_hinge);
  for (int i = 0; i < g.nv; ++i)
    if (i != 1) REQUIRE(g.joint[i].kind != JointKind::general_hinge);  // the others keep their fast kinds
}

TEST_CASE("ABA, RNEA, CRBA and the momentum pass match the 6-D baseline", "[passes][aba][rnea][crba]") {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> angle(-1.5, 1.5), rate(-4.0, 4.0), torque(-0.5, 0.5);
  for (const NamedModel& nm : test_models()) {
    const Model& model = nm.model;
    const int n = model.nv;
    Data data(model);
    baseline::Scratch base(model);
    for (int trial = 0; trial < 30; ++trial) {
      Eigen::VectorXd q(n), qd(n), tau(n);
      for (int i = 0; i < n; ++i) {
        q[i] = angle(rng);
        qd[i] = rate(rng);
        tau[i] = torque(rng);
      }
      // Armature like an implicit integrator's h * b_i, and a pivot acceleration
      // (its y part cannot act on a planar model's hinges about y: the baseline must not feel it either).
      const Eigen::VectorXd armature = 1e-3 * model.damping + Eigen::VectorXd::Constant(n, 1e-6);
      AbaOptions opts;
      opts.armature = (trial % 2 == 0) ? &armature : nullptr;
      opts.base_acceleration = (trial % 3 == 0) ? Vec3::Zero() : Vec3(2.5, 1.7, -4.0);
      CAPTURE(nm.name, n, trial);

      const Eigen::MatrixXd M = crba(model, data, q);
      const Eigen::MatrixXd Mb = baseline::crba(model, base, q);
      // Same sums in another algebra: O(n) roundings of the largest entry.
      REQUIRE((M - Mb).cwiseAbs().maxCoeff() <= 10.0 * n * kEps * Mb.cwiseAbs().maxCoeff());

      const Eigen::VectorXd t = rnea(model, data, q, qd, tau, opts.base_acceleration);
      const Eigen::VectorXd tb = baseline::rnea(model, base, q, qd, tau, opts.base_acceleration);
      REQUIRE((t - tb).cwiseAbs().maxCoeff() <= 10.0 * n * kEps * std::max(1.0, max_abs(tb)));

      REQUIRE(aba(model, data, q, qd, tau, opts) == Status::ok);
      REQUIRE(baseline::aba(model, base, q, qd, tau, opts) == Status::ok);
      // Each solves M qdd = rhs to eps cond(M) relative accuracy; the armature
      // only lowers cond, so 10 n eps cond(M) bounds the difference.
      const double tol = 10.0 * n * kEps * condition_number(Mb) * std::max(1.0, max_abs(base.qdd));
      CAPTURE(max_abs(data.qdd - base.qdd), tol);
      REQUIRE(max_abs(data.qdd - base.qdd) <= tol);

      // p = M qd and dT/dq_i = 1/2 qd^T dM/dq_i qd (central difference of the baseline CRBA).
      Eigen::VectorXd p(n), dT(n);
      momentum_and_kinetic_gradient(model, data, q, qd, p, dT);
      const Eigen::VectorXd Mqd = Mb * qd;
      REQUIRE((p - Mqd).cwiseAbs().maxCoeff() <= 10.0 * n * kEps * (Mb.cwiseAbs() * qd.cwiseAbs()).maxCoeff());
      if (trial < 3) {
        const double h = 1e-6;
        for (int i = 0; i < n; i += std::max(1, n / 5)) {
          Eigen::VectorXd qp = q, qm = q;
          qp[i] += h;
          qm[i] -= h;
          const double Tp = 0.5 * qd.dot(baseline::crba(model, base, qp) * qd);
          const double Tm = 0.5 * qd.dot(baseline::crba(model, base, qm) * qd);
          // O(h^2) truncation and eps T / h round-off.
          REQUIRE(dT[i] == Approx((Tp - Tm) / (2 * h)).margin(1e-6 * std::max(1.0, 0.5 * qd.dot(Mqd))));
        }
      }
    }
  }
}

TEST_CASE("The algorithms reject arguments of the wrong size", "[passes][input]") {
  const Model planar = build_model(fitted(false), ArmKind::planar);
  const Model spatial = build_model(fitted(true), ArmKind::spatial);
  for (const Model* m : {&planar, &spatial}) {
    const int n = m->nv;
    Data data(*m);
    const Eigen::VectorXd ok = Eigen::VectorXd::Zero(n), short_q = Eigen::VectorXd::Zero(n - 1);
    REQUIRE(aba(*m, data, ok, ok, ok) == Status::ok);
    REQUIRE_THROWS_AS(aba(*m, data, short_q, ok, ok), InputError);
    REQUIRE_THROWS_WITH(aba(*m, data, short_q, ok, ok), Catch::Contains("aba: q has size"));
    REQUIRE_THROWS_AS(aba(*m, data, ok, short_q, ok), InputError);
    REQUIRE_THROWS_AS(aba(*m, data, ok, ok, short_q), InputError);
    AbaOptions opts;
    opts.armature = &short_q;
    REQUIRE_THROWS_AS(aba(*m, data, ok, ok, ok, opts), InputError);
    REQUIRE_THROWS_AS(rnea(*m, data, ok, short_q, ok), InputError);
    REQUIRE_THROWS_AS(crba(*m, data, short_q), InputError);
    REQUIRE_THROWS_AS(forward_kinematics(*m, data, short_q), InputError);
    REQUIRE_THROWS_AS(point_position(*m, short_q, 0, Vec3::Zero()), InputError);
    Eigen::VectorXd p(n), dT(n - 1);
    REQUIRE_THROWS_AS(momentum_and_kinetic_gradient(*m, data, ok, ok, p, dT), InputError);
  }
  // A Data made for another model.
  Data planar_data(planar), spatial_data(spatial);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(planar.nv);
  REQUIRE_THROWS_AS(aba(planar, spatial_data, z, z, z), InputError);
  const Model same_size = build_model(fitted(true), ArmKind::none);  // nv 50 vs 29: another size
  Data other(same_size);
  REQUIRE_THROWS_AS(crba(planar, other, z), InputError);
}
