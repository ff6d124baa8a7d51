// The MJCF writer without MuJoCo: body merging, joints, inertias and the
// placeholder, sites, and exact number round trips.
#include <catch2/catch.hpp>

#include <charconv>
#include <cstdlib>
#include <regex>
#include <string>

#include "core/builders.hpp"
#include "core/error.hpp"
#include "core/io/mjcf.hpp"
#include "core/model_builder.hpp"
#include "core/presets.hpp"
#include "tests/fitted_model.hpp"

using namespace whip;
using whip::test::fitted_model;

namespace {

// The shortest decimal that reads back as x, as the MJCF writer prints numbers.
std::string shortest(double x) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST_CASE("a spatial whip on the spatial arm merges massless hinges into multi-joint bodies", "[mjcf]") {
  const Model m = fitted_model(ArmKind::spatial, true, 0.012);
  const std::vector<MjcfBody> bodies = mjcf_bodies(m);
  // Upper arm (J1, J2, J3), forearm (elbow), then one body per node (x, y): 2 + 25.
  REQUIRE(bodies.size() == 27);
  REQUIRE(bodies[0].name == "upper_arm");
  REQUIRE(bodies[0].joints == std::vector<int>{0, 1, 2});
  REQUIRE(bodies[1].joints == std::vector<int>{3});
  for (int k = 0; k < 25; ++k) {
    const MjcfBody& b = bodies[static_cast<std::size_t>(2 + k)];
    REQUIRE(b.name == "node_" + std::to_string(k + 1));
    REQUIRE(b.joints == std::vector<int>{4 + 2 * k, 5 + 2 * k});
    REQUIRE(b.parent == 1 + k);
  }
  const std::string xml = write_mjcf(m);
  REQUIRE(count(xml, "<body ") == 27);
  REQUIRE(count(xml, "<joint name=") == 54);
  REQUIRE(count(xml, "<inertial ") == 27);
  REQUIRE(count(xml, "name=\"tip\"") == 1);
  REQUIRE(count(xml, "name=\"target\"") == 0);  // only when asked for
  REQUIRE(count(xml, "integrator=\"Euler\"") == 1);
  REQUIRE(count(xml, "contact=\"disable\"") == 1);
  REQUIRE(count(xml, "contype=\"0\" conaffinity=\"0\"") == 1);  // the geom default
  REQUIRE(xml.find("<joint name=\"shoulder_J1\" axis=\"0 -1 0\"") != std::string::npos);
  REQUIRE(xml.find("<joint name=\"node_1_x\" axis=\"1 0 0\" stiffness=\"0\" damping=\"0\"/>") != std::string::npos);
  const test::FittedNode node = test::fitted_node();
  const std::string node_2_y = "<joint name=\"node_2_y\" axis=\"0 -1 0\" stiffness=\"" + shortest(node.k) +
                               "\" damping=\"" + shortest(node.b) + "\"/>";
  REQUIRE(xml.find(node_2_y) != std::string::npos);
  // The sphere: (2/5) m r^2, no placeholder.
  REQUIRE(count(xml, "diaginertia=\"1e-12") == 0);
}

TEST_CASE("ideal point masses carry the 1e-12 placeholder inertia", "[mjcf]") {
  const Model m = fitted_model(ArmKind::planar, false, 0.0);
  REQUIRE(mjcf_bodies(m).size() == 27);
  REQUIRE(mjcf_inertia_is_placeholder(m, m.summary.node_bodies[0], 0));
  REQUIRE_FALSE(mjcf_inertia_is_placeholder(m, m.summary.arm_bodies[0], 0));
  MjcfOptions o;
  o.target = Vec3(2.395, 0.0, 0.0);
  o.timestep = 2e-4;
  const std::string xml = write_mjcf(m, o);
  const std::string placeholder = "diaginertia=\"1e-12 1e-12 1e-12\"";
  REQUIRE(count(xml, placeholder) == 25);
  REQUIRE(xml.find("diaginertia=\"0.011917 0.011937 0.001325\"") != std::string::npos);  // table 3.1
  REQUIRE(xml.find("<site name=\"target\" pos=\"2.395 0 0\"") != std::string::npos);
  REQUIRE(xml.find("timestep=\"0.0002\"") != std::string::npos);
  o.visual_geoms = false;
  REQUIRE(count(write_mjcf(m, o), "<geom type=") == 0);
  REQUIRE(count(xml, "<geom type=\"sphere\"") == 25);
}

TEST_CASE("every written number parses back to the same double", "[mjcf]") {
  WhipSpec w = WhipSpec::uniform(3, 0.1, 0.1, 0.05, 0.005);
  w.length = {0.1, 1.0 / 3.0, 0.07};
  w.mass = {0.3, 0.2, 1.0 / 7.0};
  const Model m = build_model(w, ArmKind::none);
  const std::string xml = write_mjcf(m);
  const std::regex mass_attr("mass=\"([^\"]+)\"");
  std::vector<double> masses;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), mass_attr); it != std::sregex_iterator(); ++it)
    masses.push_back(std::strtod((*it)[1].str().c_str(), nullptr));
  REQUIRE(masses == std::vector<double>{0.3, 0.2, 1.0 / 7.0});
  REQUIRE(xml.find("pos=\"0 0 -0.3333333333333333\"") != std::string::npos);
}

TEST_CASE("a massless body that cannot be merged is refused", "[mjcf]") {
  ModelBuilder b;
  HingeSpec h;
  h.name = "lonely";
  b.add_hinge(h);  // no mass below it
  const Model m = b.build();
  REQUIRE_THROWS_AS(write_mjcf(m), InputError);
  MjcfOptions bad;
  bad.timestep = -1.0;
  REQUIRE_THROWS_AS(write_mjcf(fitted_model(ArmKind::none, false, 0.0), bad), InputError);
}
