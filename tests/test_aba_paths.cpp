// The axis-aligned ABA (dynamics/aba_axis.cpp) against the general 6-D path,
// on spatial and planar models, with armature and a pivot acceleration.
#include <algorithm>
#include <limits>
#include <random>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "core/builders.hpp"
#include "core/model_builder.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/crba.hpp"
#include "numeric_helpers.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;

namespace {


WhipSpec tapered_spatial() {
  WhipSpec w;
  for (int i = 0; i < 7; ++i) {
    w.mass.push_back(0.04 / (1.0 + i));
    w.length.push_back(0.11 - 0.01 * i);
    w.stiffness.push_back(0.3 / (1.0 + i));
    w.damping.push_back(0.02 / (1.0 + i));
  }
  w.spatial = true;
  w.node_radius = 0.02;
  return w;
}

}  // namespace

TEST_CASE("Axis-aligned ABA agrees with the general path", "[aba][spatial]") {
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> angle(-1.5, 1.5), rate(-4.0, 4.0), torque(-0.5, 0.5);
  WhipSpec fitted = whip::test::fitted_spec(25);
  fitted.spatial = true;
  fitted.node_radius = default_spatial_node_radius;
  WhipSpec planar_whip = WhipSpec::uniform(6, 0.1, 0.02, 0.05, 0.001);
  struct Case {
    const WhipSpec* whip;
    ArmKind arm;
  };
  const WhipSpec tapered = tapered_spatial();
  const Case cases[] = {{&fitted, ArmKind::spatial}, {&fitted, ArmKind::none}, {&tapered, ArmKind::spatial},
                        {&tapered, ArmKind::none}, {&planar_whip, ArmKind::planar}};
  for (const Case& cs : cases) {
    const Model model = build_model(*cs.whip, cs.arm);
    REQUIRE(model.axis_aligned);
    Data da(model), dg(model);
    const int n = model.nv;
    for (int trial = 0; trial < 30; ++trial) {
      Eigen::VectorXd q(n), qd(n), tau(n);
      for (int i = 0; i < n; ++i) {
        q[i] = angle(rng);
        qd[i] = rate(rng);
        tau[i] = torque(rng);
      }
      const Eigen::VectorXd armature = 1e-3 * model.damping + Eigen::VectorXd::Constant(n, 1e-6);
      AbaOptions opts;
      opts.armature = (trial % 2 == 0) ? &armature : nullptr;
      opts.base_acceleration = (trial % 3 == 0) ? Vec3::Zero() : Vec3(2.5, 1.7, -4.0);
      REQUIRE(aba_axis_aligned(model, da, q, qd, tau, opts) == Status::ok);
      REQUIRE(aba_general(model, dg, q, qd, tau, opts) == Status::ok);
      // Same recursion, other roundings: each solves M qdd = rhs to about
      // eps cond(M) relative; 10 n eps cond(M) bounds the difference.
      const double cond = condition_number(crba(model, dg, q));
      const double scale = std::max(1.0, dg.qdd.cwiseAbs().maxCoeff());
      const double err = (da.qdd - dg.qdd).cwiseAbs().maxCoeff();
      CAPTURE(n, trial, cond, err);
      REQUIRE(err <= 10.0 * n * kEps * cond * scale);
      if (!model.planar) {  // the dispatcher picks the axis-aligned path
        REQUIRE(aba(model, dg, q, qd, tau, opts) == Status::ok);
        REQUIRE(dg.qdd == da.qdd);
      }
    }
  }
}

TEST_CASE("A hinge off the coordinate axes leaves the axis-aligned path", "[aba]") {
  ModelBuilder b;
  HingeSpec h;
  h.axis = Vec3(0.6, 0.0, 0.8);
  h.body.mass = 0.1;
  h.body.com = Vec3(0.0, 0.0, -0.2);
  b.add_hinge(h);
  h.parent = 0;
  h.axis = Vec3(1.0, 0.0, 0.0);
  h.origin = Vec3(0.0, 0.0, -0.2);
  b.add_hinge(h);
  const Model m = b.build();
  REQUIRE_FALSE(m.axis_aligned);
  HingeSpec off_axis = h;
  ModelBuilder b2;
  off_axis.parent = -1;
  off_axis.origin = Vec3(0.1, 0.0, -0.2);  // origin on no coordinate axis
  b2.add_hinge(off_axis);
  REQUIRE_FALSE(b2.build().axis_aligned);
}
