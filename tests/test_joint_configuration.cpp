// The joint kinds' configuration rules (core/joint_configuration.hpp) through
// dynamics/configuration.hpp (issue 32): every kind integrates, differences,
// names and springs its own block, and the generic loops agree with the closed
// forms of each kind.
#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <string>

#include <catch2/catch.hpp>
#include <Eigen/Dense>

#include "core/ball_joint.hpp"
#include "core/builders.hpp"
#include "core/direction_node.hpp"
#include "core/joint_configuration.hpp"
#include "core/presets.hpp"
#include "arm_helpers.hpp"
#include "direction_helpers.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/energy.hpp"

using namespace whip;

namespace {

Model ball_arm_model(int nodes) { return test::spatial_arm(Shoulder::ball, nodes); }

struct Case {
  const char* name;
  Model model;
};

std::vector<Case> models() {
  return {{"planar hinges", build_model(preset("fitted").whip, ArmKind::planar)},
          {"hinge2 chain", test::spatial_chain(4, 0.1, 0.01, 0.05, 0.005, 0.01, NodeJoint::hinge2)},
          {"direction chain", test::spatial_chain(4, 0.1, 0.01, 0.05, 0.005, 0.01, NodeJoint::direction)},
          {"ball shoulder", ball_arm_model(3)}};
}

Eigen::VectorXd random_vector(std::mt19937& rng, int n, double scale) {
  std::normal_distribution<double> normal(0.0, scale);
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = normal(rng);
  return v;
}

}  // namespace

TEST_CASE("difference inverts integrate for every joint kind", "[joint_configuration]") {
  std::mt19937 rng(7);
  for (const Case& c : models()) {
    CAPTURE(c.name);
    Eigen::VectorXd q = neutral_configuration(c.model);
    integrate_configuration(c.model, q, random_vector(rng, c.model.nv, 0.4), 1.0);  // a generic start
    const Eigen::VectorXd v = random_vector(rng, c.model.nv, 0.3);
    Eigen::VectorXd q1 = q;
    integrate_configuration(c.model, q1, v, 0.5);
    Eigen::VectorXd back(c.model.nv);
    difference_configuration(c.model, q, q1, back);
    CHECK((back - 0.5 * v).lpNorm<Eigen::Infinity>() < 1e-12);
    check_configuration(c.model, q1, "q1");  // unit quaternions stay unit
  }
}

TEST_CASE("the names cover q and qd once each, in the kinds' own forms", "[joint_configuration]") {
  for (const Case& c : models()) {
    CAPTURE(c.name);
    const auto qn = configuration_names(c.model), vn = velocity_names(c.model);
    CHECK(static_cast<int>(qn.size()) == c.model.nq);
    CHECK(static_cast<int>(vn.size()) == c.model.nv);
    CHECK(std::set<std::string>(qn.begin(), qn.end()).size() == qn.size());
    CHECK(std::set<std::string>(vn.begin(), vn.end()).size() == vn.size());
  }
  const Model direction = test::spatial_chain(2, 0.1, 0.01, 0.05, 0.005, 0.01, NodeJoint::direction);
  CHECK(configuration_names(direction).front() == "quat1_w");
  CHECK(velocity_names(direction)[3] == "quat2_u2");
  const Model ball = ball_arm_model(1);
  CHECK(configuration_names(ball).front() == "ball1_w");
  CHECK(velocity_names(ball)[2] == "ball1_wz");
  CHECK(velocity_names(ball)[3] == "qd4");  // the elbow after the shoulder's three rates
}

TEST_CASE("vector configurations and the kinds text", "[joint_configuration]") {
  const auto all = models();
  CHECK(vector_configuration(all[0].model));
  CHECK(vector_configuration(all[1].model));
  CHECK_FALSE(vector_configuration(all[2].model));
  CHECK_FALSE(vector_configuration(all[3].model));
  CHECK(joint_kinds_text(all[2].model) == "4 direction node(s)");
  CHECK(joint_kinds_text(all[3].model) == "1 ball joint(s), 7 hinge(s)");  // elbow + 3 hinge2 nodes
}

TEST_CASE("spring energy: 1/2 k q^2 per hinge, 1/2 k theta^2 per direction node, none per ball joint",
          "[joint_configuration]") {
  std::mt19937 rng(11);
  for (const Case& c : models()) {
    CAPTURE(c.name);
    Eigen::VectorXd q = neutral_configuration(c.model);
    integrate_configuration(c.model, q, random_vector(rng, c.model.nv, 0.5), 1.0);
    double expected = 0.0;  // written from each joint's own closed form
    for (int i = 0; i < c.model.nv; ++i) {
      const Joint& j = c.model.joint[static_cast<std::size_t>(i)];
      const double k = c.model.stiffness[i];
      if (j.kind == JointKind::direction_first) {
        const Vec3 d = link_direction(q.data() + j.iq);  // the link's unit direction; rest -e_z
        const double theta = std::acos(std::clamp(-d.z(), -1.0, 1.0));
        expected += 0.5 * k * theta * theta;
      } else if (j.kind < JointKind::direction_first) {
        expected += 0.5 * k * q[j.iq] * q[j.iq];
      }
    }
    CHECK(spring_energy(c.model, q) == Approx(expected).epsilon(1e-12).margin(1e-15));
  }
}

TEST_CASE("tree names are the model files' and settings texts' words", "[joint_configuration]") {
  CHECK(std::string(joints::tree_name(JointKind::hinge)) == "hinge");
  CHECK(std::string(joints::tree_name(axis_hinge(1, -1))) == "hinge");
  CHECK(std::string(joints::tree_name(JointKind::direction_second)) == "direction_second");
  CHECK(std::string(joints::tree_name(JointKind::ball_third)) == "ball_third");
  CHECK(joints::HingeRules::mjcf != nullptr);
  CHECK(joints::DirectionRules::mjcf == nullptr);  // MJCF has no direction node
}
