// MJCF import (core/io/mjcf_import.hpp): the export -> import round trip is the
// identity, the authors' thesis-era files (tests/data, BSD-3) import as the
// presets with their node spheres, and bad files are one-line InputErrors that
// name the element.
#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "core/builders.hpp"
#include "core/error.hpp"
#include "core/io/mjcf.hpp"
#include "core/io/mjcf_import.hpp"
#include "core/presets.hpp"
#include "optimize/thesis_data.hpp"
#include "optimize/whip_task.hpp"
#include "tests/model_compare.hpp"

using namespace whip;
using whip::test::max_model_difference;

namespace {

const std::string kData = WHIP_TEST_DATA_DIR;

WhipSpec tapered(int n, bool spatial, double radius) {
  WhipSpec w;
  for (int i = 0; i < n; ++i) {
    w.mass.push_back(0.03 * (1.0 - 0.031 * i));
    w.length.push_back(0.05 + 0.0017 * i);
    w.stiffness.push_back(0.3 / (1.0 + 0.1 * i));
    w.damping.push_back(0.07 + 0.003 * i);
  }
  w.spatial = spatial;
  w.node_radius = radius;
  return w;
}

MjcfImport round_trip(const Model& m, bool with_target) {
  MjcfOptions o;
  if (with_target) o.target = Vec3(1.2345678901234567, -0.25, 0.125);
  return import_mjcf(write_mjcf(m, o), "exported.xml");
}

std::string wrap(const std::string& worldbody, const std::string& head = "") {
  return "<mujoco model=\"bad\">" + head + "<worldbody>" + worldbody + "</worldbody></mujoco>";
}

const std::string kNode =
    "<body name=\"node1\" pos=\"0 0 0\"><joint name=\"j1\" axis=\"0 -1 0\"/>"
    "<inertial pos=\"0 0 -0.1\" mass=\"0.1\" diaginertia=\"1e-12 1e-12 1e-12\"/>";

void require_error(const std::string& xml, const std::string& fragment, MjcfImportOptions o = {}) {
  try {
    import_mjcf(xml, "bad.xml", o);
    FAIL("no InputError for " << fragment);
  } catch (const InputError& e) {
    const std::string what = e.what();
    CAPTURE(what);
    REQUIRE(what.find(fragment) != std::string::npos);
    REQUIRE(what.find('\n') == std::string::npos);
  }
}

}  // namespace

TEST_CASE("export-mjcf then import gives the same model", "[mjcf][import]") {
  struct Case {
    const char* name;
    WhipSpec whip;
    ArmKind arm;
  };
  const WhipSpec fitted = preset("fitted").whip;
  WhipSpec fitted_spatial = fitted;
  fitted_spatial.spatial = true;
  fitted_spatial.node_radius = 0.012;
  WhipSpec fitted_sphere = fitted;
  fitted_sphere.node_radius = 0.02;
  const Case cases[] = {{"planar, fixed pivot, point masses", fitted, ArmKind::none},
                        {"planar + arm, point masses", fitted, ArmKind::planar},
                        {"planar + arm, spheres", fitted_sphere, ArmKind::planar},
                        {"planar tapered, fixed pivot", tapered(12, false, 0.0), ArmKind::none},
                        {"planar tapered + arm, spheres", tapered(12, false, 0.015), ArmKind::planar},
                        {"spatial, fixed pivot", fitted_spatial, ArmKind::none},
                        {"spatial + arm", fitted_spatial, ArmKind::spatial},
                        {"spatial tapered + arm, point masses", tapered(9, true, 0.0), ArmKind::spatial},
                        {"spatial tapered, fixed pivot, spheres", tapered(9, true, 0.01), ArmKind::none}};
  for (const Case& c : cases) {
    for (bool with_target : {false, true}) {
      const Model original = build_model(c.whip, c.arm);
      const MjcfImport r = round_trip(original, with_target);
      CAPTURE(c.name, with_target);
      REQUIRE(r.warning.empty());  // the exporter disables contacts
      REQUIRE(r.config.arm == c.arm);
      REQUIRE(r.config.whip.spatial == c.whip.spatial);
      REQUIRE(r.config.whip.nodes() == c.whip.nodes());
      const Model back = r.config.build();
      const double diff = max_model_difference(original, back);
      CAPTURE(diff);
      REQUIRE(diff <= 1e-15);
      REQUIRE(r.joint_names.size() == static_cast<std::size_t>(original.nv));
      for (int i = 0; i < original.nv; ++i) REQUIRE(r.joint_names[static_cast<std::size_t>(i)] == mjcf_joint_name(original, i));
      REQUIRE(r.config.target.has_value() == with_target);
      if (with_target) REQUIRE(*r.config.target == Vec3(1.2345678901234567, -0.25, 0.125));
    }
  }
}

TEST_CASE("the authors' thesis-era MJCF models import as the presets with r = 0.02 m / 0.012 m spheres",
          "[mjcf][import]") {
  struct Case {
    const char* file;
    const char* preset;
    ArmKind arm;
    bool spatial;
    double radius;
    Vec3 target;
  };
  const Case cases[] = {{"1_2D_model_w_N10.xml", "short", ArmKind::planar, false, 0.02, Vec3(1.595, 0, 0)},
                        {"1_2D_model_w_N25.xml", "fitted", ArmKind::planar, false, 0.02, Vec3(2.395, 0, 0)},
                        {"1_3D_model_w_N25_T1.xml", "fitted", ArmKind::spatial, true, 0.012, Vec3(2.395, 0, 0)}};
  for (const Case& c : cases) {
    CAPTURE(c.file);
    const MjcfImport r = load_mjcf_file(kData + "/" + c.file);
    // The files let every geom collide; the engine drops contacts and says so once.
    REQUIRE(r.warning.find("contacts dropped") != std::string::npos);
    REQUIRE(r.config.arm == c.arm);
    REQUIRE(r.config.whip.spatial == c.spatial);
    REQUIRE(r.config.whip.node_radius == c.radius);  // the sphere geom's size
    REQUIRE(r.config.target.has_value());
    REQUIRE((*r.config.target - c.target).norm() <= 1e-15);
    REQUIRE(r.tree.tip_name.find("Tip") != std::string::npos);  // geom10Tip, geom25Tip
    REQUIRE_FALSE(r.tree.tip_is_site);
    WhipSpec w = preset(c.preset).whip;
    w.spatial = c.spatial;
    w.node_radius = c.radius;
    const Model expected = build_model(w, c.arm);
    const double diff = max_model_difference(expected, r.config.build());
    CAPTURE(diff);
    REQUIRE(diff <= 1e-15);
    // Strict: the contacts are an error naming the file.
    MjcfImportOptions strict;
    strict.strict = true;
    REQUIRE_THROWS_WITH(load_mjcf_file(kData + "/" + c.file, strict), Catch::Contains("contacts dropped"));
  }
}

TEST_CASE("the imported N10 file gives the preset's L* at the thesis optimum", "[mjcf][import]") {
  const MjcfImport r = load_mjcf_file(kData + "/1_2D_model_w_N10.xml");
  const Model imported = r.config.build();
  WhipSpec w = preset("short").whip;
  w.node_radius = 0.02;
  const Model reference = build_model(w, ArmKind::planar);
  TaskOptions o;
  o.target = *r.config.target;
  o.gains = ImpedanceGains::planar();
  const ThesisOptimum opt = thesis_optimum("planar", "short");
  const TaskEvaluation a = WhipTask(imported, TaskKind::planar, o).evaluate(opt.params_vector());
  const TaskEvaluation b = WhipTask(reference, TaskKind::planar, o).evaluate(opt.params_vector());
  REQUIRE(a.ok);
  REQUIRE(b.ok);
  CAPTURE(a.L_star, b.L_star);
  REQUIRE(std::abs(a.L_star - b.L_star) <= 1e-12);
}

TEST_CASE("an arm the names do not tell is stated with arm_joints (--arm-joints)", "[mjcf][import]") {
  const Model original = build_model(preset("short").whip, ArmKind::planar);
  std::string xml = write_mjcf(original);
  for (const std::string from : {"upper_arm", "forearm"})
    for (std::size_t p = xml.find(from); p != std::string::npos; p = xml.find(from)) xml.replace(p, from.size(), "link");
  // Unnamed, the two arm hinges are taken for whip nodes, which fails the whip's checks.
  REQUIRE_THROWS_AS(import_mjcf(xml, "renamed.xml"), InputError);
  MjcfImportOptions o;
  o.arm_joints = 2;
  const MjcfImport r = import_mjcf(xml, "renamed.xml", o);
  REQUIRE(r.config.arm == ArmKind::planar);
  REQUIRE(max_model_difference(original, r.config.build()) <= 1e-15);
  o.arm_joints = 3;
  require_error(xml, "3 arm joints (given): expected 0, 2", o);
}

TEST_CASE("bad MJCF is one InputError naming the element", "[mjcf][import]") {
  require_error("<mujoco><worldbody><body>", "bad.xml:1: malformed XML");
  require_error("<robot/>", "expected <mujoco>");
  require_error(wrap("<body name=\"b\"><joint name=\"s\" type=\"slide\"/><inertial mass=\"1\" diaginertia=\"1 1 1\"/></body>"),
                "<joint name=\"s\">: joint type \"slide\": this engine has hinge joints only");
  require_error(wrap("<body name=\"b\"><freejoint name=\"f\"/></body>"), "<freejoint name=\"f\">: a free joint");
  // A missing mass: no inertial, and the only geom has mass 0.
  require_error(wrap("<body name=\"massless\"><joint name=\"j\" axis=\"0 -1 0\"/><geom type=\"sphere\" size=\"0.1\" "
                     "mass=\"0\"/></body>"),
                "<body name=\"massless\">: a moving body without mass");
  require_error(wrap("<body name=\"b\"><joint name=\"j\" axis=\"0 -1 0\" armature=\"0.01\"/><inertial mass=\"1\" "
                     "diaginertia=\"1 1 1\"/></body>"),
                "<joint name=\"j\">: armature=\"0.01\": rotor inertia (armature) is not modelled");
  require_error(wrap("<body name=\"b\"><joint name=\"j\" limited=\"true\" range=\"-1 1\"/><inertial mass=\"1\" "
                     "diaginertia=\"1 1 1\"/></body>"),
                "<joint name=\"j\">: joint limits are not modelled");
  require_error(wrap("<body name=\"tilted\" euler=\"0 0.5 0\"><joint/><inertial mass=\"1\" diaginertia=\"1 1 1\"/></body>"),
                "<body name=\"tilted\">: euler=\"0 0.5 0\": a rotated body frame is not imported");
  require_error(wrap(kNode + "</body>", "<equality><weld body1=\"node1\"/></equality>"),
                "<weld>: <equality> constraints change the dynamics");
  require_error(wrap(kNode + "</body>", "<actuator><position joint=\"j1\" kp=\"10\"/></actuator>"),
                "<position>: only <motor> actuators");
  require_error(wrap(kNode + "</body>", "<option gravity=\"0 0 -9.8\"/>"), "<option gravity=\"0 0 -9.8\">: expected 0 0 -9.81");
  require_error(wrap(kNode + "</body>", "<option viscosity=\"0.1\"/>"), "viscosity: fluid forces are not modelled");
  require_error(wrap(kNode + "<geom type=\"mesh\" mesh=\"m\" mass=\"1\"/></body>", "<compiler inertiafromgeom=\"true\"/>"),
                "geom type \"mesh\" with mass");
  require_error(wrap("<body name=\"b\"><joint name=\"j\" axis=\"0 -1 0\"/><inertial mass=\"x\" diaginertia=\"1 1 1\"/></body>"),
                "mass=\"x\": expected 1 finite number");
  // Recognition: a node whose inertia is not a sphere's.
  require_error(wrap("<body name=\"n\"><joint name=\"j\" axis=\"0 -1 0\"/><inertial pos=\"0 0 -0.1\" mass=\"0.1\" "
                     "diaginertia=\"1 2 3\"/></body>"),
                "joint 'j' (body 'n'): node inertia diag(1, 2, 3)");
  // A well-formed node imports (the point mass placeholder maps back to 0).
  const MjcfImport ok = import_mjcf(wrap(kNode + "</body>"), "ok.xml");
  REQUIRE(ok.config.whip.node_radius == 0.0);
  REQUIRE(ok.config.whip.length == std::vector<double>{0.1});
  REQUIRE(ok.warning.find("1 colliding geoms") == std::string::npos);
}

TEST_CASE("geom masses give MuJoCo's inertias: sphere, capsule, cylinder", "[mjcf][import]") {
  // One body: a capsule along z from 0 to -0.2 (r 0.01, 0.05 kg) and a sphere at -0.2 (r 0.02, 0.1 kg).
  const std::string xml = wrap(
      "<body name=\"n\"><joint name=\"j\" axis=\"0 -1 0\"/>"
      "<geom type=\"capsule\" fromto=\"0 0 0 0 0 -0.2\" size=\"0.01\" mass=\"0.05\"/>"
      "<geom type=\"sphere\" pos=\"0 0 -0.2\" size=\"0.02\" mass=\"0.1\"/></body>",
      "<option><flag contact=\"disable\"/></option>");
  const MjcfTree t = parse_mjcf_tree(xml, "geoms.xml");
  REQUIRE(t.hinges.size() == 1);
  const Inertia& I = t.hinges[0].inertia;
  REQUIRE(I.mass == Approx(0.15).epsilon(1e-15));
  REQUIRE(I.com.z() == Approx((0.05 * -0.1 + 0.1 * -0.2) / 0.15).epsilon(1e-15));
  // By hand: the capsule's cylinder (h 0.2) and two hemispheres, masses by volume.
  const double r = 0.01, H = 0.2, ms = 0.05 * 4 * r / (4 * r + 3 * H), mc = 0.05 - ms;
  const double cap_perp = mc * (3 * r * r + H * H) / 12 + 0.4 * ms * r * r + ms * H * (3 * r + 2 * H) / 8;
  const double cz = I.com.z();
  const double perp = cap_perp + 0.05 * (-0.1 - cz) * (-0.1 - cz) + 0.4 * 0.1 * 0.0004 + 0.1 * (-0.2 - cz) * (-0.2 - cz);
  REQUIRE(I.inertia_com(0, 0) == Approx(perp).epsilon(1e-14));
  REQUIRE(I.inertia_com(1, 1) == Approx(perp).epsilon(1e-14));
  REQUIRE(I.inertia_com(2, 2) == Approx(mc * r * r / 2 + 0.4 * ms * r * r + 0.4 * 0.1 * 0.0004).epsilon(1e-14));
  REQUIRE(t.contact_geoms == 0);  // contacts disabled by the flag
  // The tip falls back to the last body's geom with mass: the sphere.
  REQUIRE(t.tip_offset.z() == -0.2);
}
