// Input validation: every bad model is rejected with whip::InputError, and the
// named presets load with the table values.
#include <cmath>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "core/builders.hpp"
#include "core/error.hpp"
#include "core/model_builder.hpp"
#include "core/presets.hpp"

using namespace whip;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

WhipSpec good_whip() { return WhipSpec::uniform(3, 0.1, 0.1, 0.05, 0.005); }

}  // namespace

TEST_CASE("Whip with fewer than one node is rejected", "[validation]") {
  REQUIRE_THROWS_AS(WhipSpec::uniform(0, 0.1, 0.1, 0.05, 0.005), InputError);
  REQUIRE_THROWS_AS(WhipSpec::uniform(-3, 0.1, 0.1, 0.05, 0.005), InputError);
  WhipSpec empty;
  REQUIRE_THROWS_AS(empty.validate(), InputError);
  REQUIRE_THROWS_AS(build_model(empty, ArmKind::none), InputError);
}

TEST_CASE("Bad node mass and length are rejected", "[validation]") {
  for (double bad : {0.0, -0.1, kNaN, kInf, -kInf}) {
    CAPTURE(bad);
    REQUIRE_THROWS_AS(build_model(WhipSpec::uniform(3, 0.1, bad, 0.05, 0.005), ArmKind::none), InputError);
    REQUIRE_THROWS_AS(build_model(WhipSpec::uniform(3, bad, 0.1, 0.05, 0.005), ArmKind::none), InputError);
    // A single bad node in a per-node vector, and through the arm builders too.
    WhipSpec w = good_whip();
    w.mass[2] = bad;
    REQUIRE_THROWS_AS(build_model(w, ArmKind::planar), InputError);
    w = good_whip();
    w.length[1] = bad;
    w.spatial = true;
    REQUIRE_THROWS_AS(build_model(w, ArmKind::spatial), InputError);
  }
}

TEST_CASE("Negative or non-finite stiffness, damping and radius are rejected", "[validation]") {
  for (double bad : {-1e-9, -0.3, kNaN, kInf}) {
    CAPTURE(bad);
    REQUIRE_THROWS_AS(build_model(WhipSpec::uniform(3, 0.1, 0.1, bad, 0.005), ArmKind::none), InputError);
    REQUIRE_THROWS_AS(build_model(WhipSpec::uniform(3, 0.1, 0.1, 0.05, bad), ArmKind::none), InputError);
    WhipSpec w = good_whip();
    w.node_radius = bad;
    REQUIRE_THROWS_AS(build_model(w, ArmKind::none), InputError);
  }
  // Zero k, b and r are allowed.
  WhipSpec w = WhipSpec::uniform(3, 0.1, 0.1, 0.0, 0.0);
  w.node_radius = 0.0;
  REQUIRE_NOTHROW(build_model(w, ArmKind::none));
}

TEST_CASE("Mismatched per-node vector sizes are rejected", "[validation]") {
  WhipSpec w = good_whip();
  w.length.pop_back();
  REQUIRE_THROWS_AS(build_model(w, ArmKind::none), InputError);
  w = good_whip();
  w.stiffness.push_back(0.05);
  REQUIRE_THROWS_AS(build_model(w, ArmKind::none), InputError);
  w = good_whip();
  w.damping.clear();
  REQUIRE_THROWS_AS(w.validate(), InputError);
}

TEST_CASE("Non-unit hinge axes are rejected by ModelBuilder", "[validation]") {
  for (const Vec3& axis : {Vec3(0.0, -2.0, 0.0), Vec3(0.0, 0.0, 0.0), Vec3(1.0, 1.0, 0.0), Vec3(0.0, -1.0 - 1e-9, 0.0),
                           Vec3(kNaN, 0.0, 0.0)}) {
    ModelBuilder b;
    HingeSpec h;
    h.axis = axis;
    h.body.mass = 1.0;
    CAPTURE(axis.transpose());
    REQUIRE_THROWS_AS(b.add_hinge(h), InputError);
  }
  ModelBuilder b;
  HingeSpec h;
  h.axis = Vec3(0.6, 0.0, 0.8);  // unit
  h.body.mass = 1.0;
  REQUIRE_NOTHROW(b.add_hinge(h));
}

TEST_CASE("Arm and whip kinds must match", "[validation]") {
  WhipSpec w = good_whip();
  w.spatial = true;
  REQUIRE_THROWS_AS(build_model(w, ArmKind::planar), InputError);
  REQUIRE_NOTHROW(build_model(w, ArmKind::spatial));
  w.spatial = false;
  REQUIRE_THROWS_AS(build_model(w, ArmKind::spatial), InputError);
  REQUIRE_NOTHROW(build_model(w, ArmKind::planar));
}

TEST_CASE("Unknown presets and invalid JSON are rejected", "[validation][presets]") {
  REQUIRE_THROWS_AS(preset("nope"), InputError);
  REQUIRE_THROWS_AS(preset(""), InputError);
  REQUIRE_THROWS_AS(parse_model_json("{ not json", "test"), InputError);
  REQUIRE_THROWS_AS(parse_model_json("", "test"), InputError);
  REQUIRE_THROWS_AS(parse_model_json("[1, 2]", "test"), InputError);
  REQUIRE_THROWS_AS(parse_model_json(R"({"whip": {"nodes": 0, "length": 0.1, "mass": 0.1}})", "test"), InputError);
  REQUIRE_THROWS_AS(parse_model_json(R"({"whip": {"nodes": 2, "length": [0.1], "mass": 0.1}})", "test"), InputError);
  REQUIRE_THROWS_AS(parse_model_json(R"({"whip": {"nodes": 2, "length": 0.1, "mass": -0.1}})", "test"), InputError);
  REQUIRE_THROWS_AS(parse_model_json(R"({"whip": {"nodes": 2, "length": 0.1, "mass": 0.1}, "arm": "leg"})", "test"),
                    InputError);
  // The same file without the mistakes loads.
  const ModelConfig c = parse_model_json(R"({"whip": {"nodes": 2, "length": [0.1, 0.2], "mass": 0.1}})", "test");
  REQUIRE(c.whip.nodes() == 2);
  REQUIRE(c.whip.length[1] == 0.2);
  REQUIRE(c.whip.stiffness[1] == 0.0);
}

TEST_CASE("Presets load with the table values", "[presets]") {
  struct Row {
    const char* name;
    int nodes;
    double length, mass, stiffness, damping;
  };
  const Row rows[] = {{"short", 10, 0.1, 0.1, 0.05, 0.005},
                      {"medium", 15, 0.1, 0.1, 0.05, 0.005},
                      {"long", 20, 0.1, 0.1, 0.05, 0.005},
                      // Table 6.1: 25 nodes of a 1.8 m, 0.3 kg whip; k and b as identified
                      // (tests/test_studies.cpp refits them from the lowest mode).
                      {"fitted", 25, 1.8 / 25, 0.3 / 25, preset("fitted").whip.stiffness[0],
                       preset("fitted").whip.damping[0]}};
  for (const Row& r : rows) {
    CAPTURE(r.name);
    const ModelConfig c = preset(r.name);
    REQUIRE(c.whip.nodes() == r.nodes);
    REQUIRE_FALSE(c.whip.spatial);
    REQUIRE(c.arm == ArmKind::none);
    for (int i = 0; i < r.nodes; ++i) {
      const auto u = static_cast<std::size_t>(i);
      // JSON decimal -> double and the literal here round to the same double (1.8 / 25: to round-off).
      REQUIRE(c.whip.length[u] == Approx(r.length).epsilon(1e-15));
      REQUIRE(c.whip.mass[u] == Approx(r.mass).epsilon(1e-15));
      REQUIRE(c.whip.stiffness[u] == r.stiffness);
      REQUIRE(c.whip.damping[u] == r.damping);
    }
    const Model m = c.build();
    REQUIRE(m.nv == r.nodes);
    REQUIRE(m.summary.whip_nodes == r.nodes);
  }
}
