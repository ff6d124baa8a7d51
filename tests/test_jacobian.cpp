// point_jacobian against central differences of forward kinematics, and the
// centre of mass and subtree masses against hand sums.
#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "core/builders.hpp"
#include "dynamics/jacobian.hpp"
#include "dynamics/kinematics.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;

namespace {

struct Point {
  int body;
  Vec3 local;
};

Model arm_and_whip(bool spatial, int nodes) {
  WhipSpec w = whip::test::fitted_spec(nodes);
  w.spatial = spatial;
  w.node_radius = spatial ? 0.012 : 0.0;
  return build_model(w, spatial ? ArmKind::spatial : ArmKind::planar);
}

// The tip, every node mass but the last, and two off-axis points on the limbs
// (out of the x-z plane too, which a planar model must still handle).
std::vector<Point> sample_points(const Model& model) {
  std::vector<Point> pts{{model.tip_body, model.tip_offset}};
  const ModelSummary& s = model.summary;
  for (std::size_t i = 0; i + 1 < s.node_bodies.size(); i += 2)
    pts.push_back({s.node_bodies[i], model.inertia[s.node_bodies[i]].com});
  pts.push_back({s.arm_bodies.at(0), Vec3(0.02, -0.01, -0.15)});
  pts.push_back({s.arm_bodies.at(1), Vec3(-0.01, 0.03, -0.2)});
  return pts;
}

void check_jacobians(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-1.2, 1.2);
  Data data(model), probe(model);
  const int n = model.nv;
  const double h = 1e-6;
  // Central differences of a point at most L = reach of the model from any
  // joint: truncation h^2/6 L (third derivative of rotations is O(L)) ~ 1e-13 L,
  // round-off eps L / h ~ 2e-10 L. 1e-8 L leaves a wide margin.
  const double reach = 0.294 + 0.291 + model.summary.whip_length;
  const double tol = 1e-8 * reach;
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = angle(rng);
    forward_kinematics(model, data, q);
    for (const Point& p : sample_points(model)) {
      PointJacobian J(3, n);
      point_jacobian(model, data, p.body, p.local, J);
      PointJacobian J_fd(3, n);
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        forward_kinematics(model, probe, qp);
        const Vec3 xp = body_point(probe, p.body, p.local);
        forward_kinematics(model, probe, qm);
        const Vec3 xm = body_point(probe, p.body, p.local);
        J_fd.col(j) = (xp - xm) / (2.0 * h);
      }
      CAPTURE(trial, p.body, p.local.transpose(), (J - J_fd).cwiseAbs().maxCoeff(), tol);
      REQUIRE((J - J_fd).cwiseAbs().maxCoeff() <= tol);
    }
    // The tip moves with every joint: no zero column (a planar model's points
    // in the plane move in x-z only).
    PointJacobian Jt(3, n);
    point_jacobian(model, data, model.tip_body, model.tip_offset, Jt);
    for (int j = 0; j < n; ++j) REQUIRE(Jt.col(j).norm() > 0.0);
    if (model.planar) REQUIRE(Jt.row(1).cwiseAbs().maxCoeff() == 0.0);
  }
}

}  // namespace

TEST_CASE("point_jacobian matches finite differences (planar arm and whip)", "[jacobian]") {
  std::mt19937 rng(11);
  const Model model = arm_and_whip(false, 6);
  REQUIRE(model.planar);
  check_jacobians(model, rng);
}

TEST_CASE("point_jacobian matches finite differences (spatial arm and whip)", "[jacobian]") {
  std::mt19937 rng(13);
  const Model model = arm_and_whip(true, 5);
  REQUIRE_FALSE(model.planar);
  check_jacobians(model, rng);
}

TEST_CASE("Jacobian columns of joints off the body's path are zero", "[jacobian]") {
  const Model model = arm_and_whip(true, 4);
  Data data(model);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(model.nv, 0.3);
  forward_kinematics(model, data, q);
  const int node2 = model.summary.node_bodies[1];  // joints after node 2 do not move it
  PointJacobian J(3, model.nv);
  point_jacobian(model, data, node2, model.inertia[node2].com, J);
  for (int j = node2 + 1; j < model.nv; ++j) REQUIRE(J.col(j).isZero(0.0));
}

TEST_CASE("Centre of mass of a planar whip on a pivot by hand", "[jacobian][com]") {
  WhipSpec w;
  w.mass = {0.3, 0.1, 0.05};
  w.length = {0.4, 0.25, 0.1};
  w.stiffness = {0.0, 0.0, 0.0};
  w.damping = {0.0, 0.0, 0.0};
  const Model model = build_model(w, ArmKind::none);
  Data data(model);
  Eigen::VectorXd q(3);
  q << 0.5, -1.1, 2.0;
  forward_kinematics(model, data, q);
  // Absolute angles th_i = q_1 + ... + q_i; node i at sum_j l_j (sin th_j, 0, -cos th_j).
  Vec3 p = Vec3::Zero(), weighted = Vec3::Zero();
  double th = 0.0, mass = 0.0;
  for (int i = 0; i < 3; ++i) {
    th += q[i];
    p += w.length[i] * Vec3(std::sin(th), 0.0, -std::cos(th));
    weighted += w.mass[i] * p;
    mass += w.mass[i];
  }
  const Vec3 com = center_of_mass(model, data);
  // A few dozen flops on O(0.75 m) lengths.
  REQUIRE((com - weighted / mass).cwiseAbs().maxCoeff() <= 1e-15);
  REQUIRE(total_mass(model) == Approx(0.45).epsilon(1e-15));
  REQUIRE((tip_position(model, data) - p).cwiseAbs().maxCoeff() <= 1e-15);
}

TEST_CASE("Centre of mass of the arm and whip hanging straight down by hand", "[jacobian][com]") {
  const ArmSpec arm;
  const int nodes = 5;
  const double l = whip::test::fitted_node().l, m = whip::test::fitted_node().m;
  for (bool spatial : {false, true}) {
    const Model model = arm_and_whip(spatial, nodes);
    Data data(model);
    forward_kinematics(model, data, Eigen::VectorXd::Zero(model.nv));
    const double hand = arm.upper_length + arm.fore_length;
    double mz = -arm.upper_mass * arm.upper_com - arm.fore_mass * (arm.upper_length + arm.fore_com);
    for (int i = 1; i <= nodes; ++i) mz -= m * (hand + i * l);
    const double M = arm.upper_mass + arm.fore_mass + nodes * m;
    const Vec3 com = center_of_mass(model, data);
    CAPTURE(spatial, com.transpose());
    REQUIRE(com.x() == 0.0);
    REQUIRE(com.y() == 0.0);
    REQUIRE(com.z() == Approx(mz / M).epsilon(1e-14));
    REQUIRE(total_mass(model) == Approx(M).epsilon(1e-15));
  }
}

TEST_CASE("Subtree masses are the masses outboard of each joint", "[jacobian][mass]") {
  const ArmSpec arm;
  const int nodes = 4;
  const double m = 0.012;
  for (bool spatial : {false, true}) {
    const Model model = arm_and_whip(spatial, nodes);
    const std::vector<double> sub = subtree_masses(model);
    REQUIRE(static_cast<int>(sub.size()) == model.nv);
    const double whip_mass = nodes * m, total = arm.upper_mass + arm.fore_mass + whip_mass;
    // Shoulder joints (J1, J2 massless bodies in the spatial arm) carry everything.
    const int upper = model.summary.arm_bodies[0], fore = model.summary.arm_bodies[1];
    for (int j = 0; j <= upper; ++j) REQUIRE(sub[j] == Approx(total).epsilon(1e-15));
    REQUIRE(sub[fore] == Approx(arm.fore_mass + whip_mass).epsilon(1e-15));
    // Node i (1-based) carries nodes i..N; a spatial node's massless x body the same.
    for (int i = 0; i < nodes; ++i) {
      const int body = model.summary.node_bodies[i];
      const double expected = (nodes - i) * m;
      REQUIRE(sub[body] == Approx(expected).epsilon(1e-14));
      if (spatial) {
        REQUIRE(model.parent[body] == body - 1);
        REQUIRE(model.inertia[body - 1].mass == 0.0);
        REQUIRE(sub[body - 1] == Approx(expected).epsilon(1e-14));
      }
    }
  }
}
