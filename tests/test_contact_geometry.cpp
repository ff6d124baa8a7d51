// Issue 39: the contact geometry, MuJoCo's pair filter, the primitives and the
// MJCF contact import (tests/mujoco/test_contact_mujoco.cpp compares the
// whole against MuJoCo 2.2.2).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/builders.hpp"
#include "core/error.hpp"
#include "core/io/mjcf_contacts.hpp"
#include "core/io/mjcf_import.hpp"
#include "core/io/model_file.hpp"
#include "core/presets.hpp"
#include "dynamics/contact_detect.hpp"

using namespace whip;

namespace {

const std::string n10 = std::string(WHIP_TEST_DATA_DIR) + "/1_2D_model_w_N10.xml";

bool has_pair(const ContactModel& c, const std::string& a, const std::string& b) {
  for (const auto& p : c.pairs) {
    const std::string& x = c.geoms[static_cast<std::size_t>(p[0])].name;
    const std::string& y = c.geoms[static_cast<std::size_t>(p[1])].name;
    if ((x == a && y == b) || (x == b && y == a)) return true;
  }
  return false;
}

MjcfContacts contacts_of(const std::string& xml) {
  const MjcfImport imp = import_mjcf(xml, "test.xml");
  const Model model = imp.config.build();
  return mjcf_contacts(xml, "test.xml", imp, model);
}

std::string with_geom_attribute(const std::string& attribute) {
  std::string xml = read_model_text(n10);
  const std::string at = "name=\"geom3\"";
  xml.insert(xml.find(at) + at.size(), " " + attribute);
  return xml;
}

}  // namespace

TEST_CASE("sphere-sphere: depth, normal from geom 1 to 2, the point midway", "[contact]") {
  Contact c;
  REQUIRE(sphere_sphere(Vec3(0, 0, 0), 0.02, Vec3(0.03, 0, 0), 0.02, Vec3::UnitZ(), Vec3::UnitZ(), &c) == 1);
  REQUIRE(c.dist == Approx(-0.01).margin(1e-16));
  REQUIRE((c.frame.row(0).transpose() - Vec3::UnitX()).norm() < 1e-15);
  REQUIRE((c.pos - Vec3(0.015, 0, 0)).norm() < 1e-15);
  // mju_makeFrame: tangent 1 is (0, 1, 0) for a normal in the x-z plane, the frame right-handed.
  REQUIRE((c.frame.row(1).transpose() - Vec3::UnitY()).norm() < 1e-15);
  REQUIRE((c.frame * c.frame.transpose() - Mat3::Identity()).norm() < 1e-15);
  REQUIRE(c.frame.determinant() == Approx(1.0));
  REQUIRE(sphere_sphere(Vec3(0, 0, 0), 0.02, Vec3(0.0401, 0, 0), 0.02, Vec3::UnitZ(), Vec3::UnitZ(), &c) == 0);
}

TEST_CASE("sphere-capsule and capsule-capsule: closest points of the segments", "[contact]") {
  Contact c[4];
  // A sphere beside the middle of a vertical capsule, then beyond its end (the cap).
  REQUIRE(sphere_capsule(Vec3(0.025, 0, 0), 0.02, Vec3::Zero(), Vec3::UnitZ(), 0.05, 0.01, Vec3::UnitZ(), c) == 1);
  REQUIRE(c[0].dist == Approx(-0.005));
  REQUIRE(c[0].frame(0, 0) == Approx(-1.0));  // from the sphere towards the axis
  REQUIRE(sphere_capsule(Vec3(0, 0, 0.075), 0.02, Vec3::Zero(), Vec3::UnitZ(), 0.05, 0.01, Vec3::UnitZ(), c) == 1);
  REQUIRE(c[0].dist == Approx(-0.005));
  // Crossing at right angles, offset 0.015 along y: the common perpendicular.
  REQUIRE(capsule_capsule(Vec3::Zero(), Vec3::UnitX(), 0.05, 0.01, Vec3(0, 0.015, 0), Vec3::UnitZ(), 0.05, 0.01, c) == 1);
  REQUIRE(c[0].dist == Approx(-0.005));
  REQUIRE(c[0].frame(0, 1) == Approx(1.0));
  // Parallel, side by side and overlapping in length: MuJoCo's two end contacts.
  REQUIRE(capsule_capsule(Vec3::Zero(), Vec3::UnitZ(), 0.05, 0.01, Vec3(0.015, 0, 0.02), Vec3::UnitZ(), 0.05, 0.01, c) == 2);
  REQUIRE(c[0].dist == Approx(-0.005));
  REQUIRE(c[1].dist == Approx(-0.005));
  REQUIRE(std::abs(c[0].pos.z() - c[1].pos.z()) == Approx(0.08));  // capsule 1's top end, capsule 2's bottom end
}

TEST_CASE("the authors' N10 file: its geoms, MuJoCo's filter and the preset's geometry", "[contact][mjcf]") {
  const MjcfImport imp = load_mjcf_file(n10);
  const Model model = imp.config.build();
  const MjcfContacts c = load_mjcf_contacts(n10, imp, model);
  REQUIRE(c.has_contacts);
  REQUIRE(c.contacts.geoms.size() == 26);  // 2 + 3 on the arm, 2 per node, the target
  // Same body, parent and child: never; two bodies apart, the arm and the target: yes.
  REQUIRE_FALSE(has_pair(c.contacts, "geom1", "geom2"));
  REQUIRE_FALSE(has_pair(c.contacts, "geom_EE", "geom1"));
  REQUIRE_FALSE(has_pair(c.contacts, "shoulderGeom", "elbowGeom"));
  REQUIRE(has_pair(c.contacts, "geom1", "geom3"));
  REQUIRE(has_pair(c.contacts, "shoulderGeom", "geom1"));
  REQUIRE(has_pair(c.contacts, "target", "geom10Tip"));
  REQUIRE(has_pair(c.contacts, "target", "shoulderGeom"));
  for (const auto& p : c.contacts.pairs) {
    const ContactGeom& a = c.contacts.geoms[static_cast<std::size_t>(p[0])];
    const ContactGeom& b = c.contacts.geoms[static_cast<std::size_t>(p[1])];
    REQUIRE(a.body != b.body);
    REQUIRE(a.shape <= b.shape);  // MuJoCo orders a pair by geom type
    if (a.body >= 0 && b.body >= 0) REQUIRE((model.parent[static_cast<std::size_t>(a.body)] != b.body &&
                                             model.parent[static_cast<std::size_t>(b.body)] != a.body));
  }
  // The preset at the file's radii has the file's geometry: the same geoms (as sets) and pairs.
  WhipSpec w = preset("short").whip;
  w.node_radius = 0.02;
  const Model built = build_model(w, ArmKind::planar);
  const ContactModel p = whip_contact_model(built, WhipGeometry{}, &*imp.config.target);
  REQUIRE(p.geoms.size() == c.contacts.geoms.size());
  REQUIRE(p.pairs.size() == c.contacts.pairs.size());
  for (const ContactGeom& g : c.contacts.geoms) {
    const bool found = std::any_of(p.geoms.begin(), p.geoms.end(), [&](const ContactGeom& h) {
      return h.body == g.body && h.shape == g.shape && (h.pos - g.pos).norm() < 1e-12 &&
             std::abs(h.radius - g.radius) < 1e-12 && std::abs(h.half_length - g.half_length) < 1e-12 &&
             (g.shape == ContactGeom::Shape::sphere || std::abs(std::abs(h.axis.dot(g.axis)) - 1.0) < 1e-12);
    });
    CAPTURE(g.name);
    REQUIRE(found);
  }
}

TEST_CASE("MJCF contact import: exclude and contype honoured, unsupported settings refused", "[contact][mjcf]") {
  std::string xml = read_model_text(n10);
  const std::string end = "</mujoco>";
  xml.insert(xml.rfind(end), "<contact><exclude body1=\"node1\" body2=\"node3\"/></contact>");
  const MjcfContacts ex = contacts_of(xml);
  REQUIRE_FALSE(has_pair(ex.contacts, "geom1", "geom3"));
  REQUIRE(has_pair(ex.contacts, "geom1", "geom4"));
  const MjcfContacts off = contacts_of(with_geom_attribute("contype=\"0\" conaffinity=\"0\""));
  REQUIRE(off.contacts.geoms.size() == 25);
  const MjcfContacts one_way = contacts_of(with_geom_attribute("contype=\"2\" conaffinity=\"2\""));
  REQUIRE_FALSE(has_pair(one_way.contacts, "geom1", "geom3"));  // 2 & 1 = 0 both ways
  for (const char* a : {"condim=\"1\"", "friction=\"0.5\"", "solref=\"0.01 1\"", "margin=\"0.01\""}) {
    CAPTURE(a);
    REQUIRE_THROWS_WITH(contacts_of(with_geom_attribute(a)),
                        Catch::Contains("geom3") && Catch::Contains(std::string(a).substr(0, 4)));
  }
  std::string box = read_model_text(n10);
  const std::string sphere = "type=\"sphere\" pos=\" 1.5950  0.0000  0.0000\" material=\"LimbColor\" mass=\"0\" size=\"0.03\"";
  REQUIRE(box.find(sphere) != std::string::npos);
  box.replace(box.find(sphere), sphere.size(), "type=\"box\" pos=\"1.595 0 0\" size=\"0.03 0.03 0.03\"");
  REQUIRE_THROWS_WITH(contacts_of(box), Catch::Contains("target") && Catch::Contains("type=\"box\""));
  std::string pair = read_model_text(n10);
  pair.insert(pair.rfind(end), "<contact><pair geom1=\"geom1\" geom2=\"geom3\"/></contact>");
  REQUIRE_THROWS_WITH(contacts_of(pair), Catch::Contains("<pair") && Catch::Contains("predefined"));
}
