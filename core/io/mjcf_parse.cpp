// MJCF -> MjcfTree: the subset of MuJoCo's XML that describes hinge trees of
// rigid bodies (core/io/mjcf_import.hpp). Geom inertias follow MuJoCo's compiler
// (user_objects.cc, mjCGeom::SetInertia): a geom's mass is its mass attribute,
// else density (1000) x volume, spread uniformly over the solid.
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/io/mjcf.hpp"
#include "core/io/mjcf_import.hpp"

namespace whip {
namespace {

using tinyxml2::XMLElement;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
bool named_like(const char* name, const char* what) { return name && lower(name).find(what) != std::string::npos; }

struct GeomMass {
  double mass = 0.0;
  Vec3 pos = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();  // about pos, body axes
  double sphere_radius = -1.0;
};

class Parser {
 public:
  Parser(std::string source) : source_(std::move(source)) {}

  MjcfTree run(const tinyxml2::XMLDocument& doc) {
    const XMLElement* root = doc.RootElement();
    if (!root || std::string(root->Name()) != "mujoco")
      throw InputError(fmt::format("{}: the root element is <{}>: expected <mujoco>", source_, root ? root->Name() : ""));
    if (const char* n = root->Attribute("model")) tree_.model_name = n;
    // Settings first: they apply to the whole document whatever the order.
    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "compiler") compiler(e);
      else if (tag == "option") option(e);
      else if (tag == "default") defaults(e, true);
    }
    for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "worldbody") world(e);
      else if (tag == "actuator") actuators(e);
      else if (tag == "contact") contact(e);
      else if (tag == "equality" || tag == "tendon") {
        if (e->FirstChildElement())
          fail(e->FirstChildElement(), fmt::format("<{}> constraints change the dynamics and are not modelled", tag));
      } else if (tag == "include") {
        fail(e, "<include> is not supported: expected one self-contained file");
      } else if (tag != "compiler" && tag != "option" && tag != "default" && tag != "size" && tag != "visual" &&
                 tag != "statistic" && tag != "asset" && tag != "sensor" && tag != "keyframe" && tag != "custom" &&
                 tag != "extension") {
        fail(e, "not part of the imported MJCF subset");
      }
    }
    if (predefined_only_) tree_.contact_geoms = 0;  // only <contact><pair> collides
    if (!contacts_enabled_) tree_.contact_geoms = tree_.contact_pairs = 0;
    finish_tip();
    return tree_;
  }

 private:
  // ---- errors and attributes ------------------------------------------------
  std::string where(const XMLElement* e) const {
    const char* name = e->Attribute("name");
    return fmt::format("{}:{}: <{}{}>", source_, e->GetLineNum(), e->Name(),
                       name ? fmt::format(" name=\"{}\"", name) : std::string());
  }
  [[noreturn]] void fail(const XMLElement* e, const std::string& why) const {
    throw InputError(fmt::format("{}: {}", where(e), why));
  }

  const char* attr(const XMLElement* e, const char* name) const {
    if (const char* v = e->Attribute(name)) return v;
    const auto d = defaults_.find(e->Name());
    if (d == defaults_.end()) return nullptr;
    const auto a = d->second.find(name);
    return a == d->second.end() ? nullptr : a->second.c_str();
  }

  std::vector<double> numbers(const XMLElement* e, const char* name, std::size_t n_min, std::size_t n_max) const {
    const char* text = attr(e, name);
    std::vector<double> out;
    if (!text) return out;
    const char* p = text;
    while (true) {
      while (*p && std::isspace(static_cast<unsigned char>(*p))) ++p;
      if (!*p) break;
      char* end = nullptr;
      const double x = std::strtod(p, &end);
      if (end == p || !std::isfinite(x))
        fail(e, fmt::format("{}=\"{}\": expected {} finite number(s)", name, text, n_min));
      out.push_back(x);
      p = end;
    }
    if (out.size() < n_min || out.size() > n_max)
      fail(e, fmt::format("{}=\"{}\": expected {} number(s)", name, text,
                          n_min == n_max ? fmt::format("{}", n_min) : fmt::format("{} to {}", n_min, n_max)));
    return out;
  }
  double number(const XMLElement* e, const char* name, double fallback) const {
    const auto v = numbers(e, name, 1, 1);
    return v.empty() ? fallback : v[0];
  }
  Vec3 vec3(const XMLElement* e, const char* name, const Vec3& fallback) const {
    const auto v = numbers(e, name, 3, 3);
    return v.empty() ? fallback : Vec3(v[0], v[1], v[2]);
  }
  bool flag(const XMLElement* e, const char* name, bool fallback) const {
    const char* v = attr(e, name);
    if (!v) return fallback;
    const std::string s = v;
    if (s == "true") return true;
    if (s == "false") return false;
    fail(e, fmt::format("{}=\"{}\": expected true or false", name, s));
  }
  void require_zero(const XMLElement* e, const char* name, const char* why) const {
    for (double x : numbers(e, name, 1, 6))
      if (x != 0.0) fail(e, fmt::format("{}=\"{}\": {}", name, attr(e, name), why));
  }
  void no_class(const XMLElement* e) const {
    for (const char* a : {"class", "childclass"})
      if (const char* c = e->Attribute(a); c && std::string(c) != "main")
        fail(e, fmt::format("{}=\"{}\": default classes are not imported (only the top-level <default>)", a, c));
  }
  // A frame orientation other than the identity (the engine's bodies are aligned with their parents at q = 0).
  void require_identity_frame(const XMLElement* e, const char* what) const {
    const auto bad = [&](const char* a) {
      fail(e, fmt::format("{}=\"{}\": {} is not imported: expected frames aligned with their parent", a, attr(e, a),
                          what));
    };
    if (attr(e, "quat")) {
      const auto q = numbers(e, "quat", 4, 4);
      if (!(q[1] == 0.0 && q[2] == 0.0 && q[3] == 0.0 && q[0] > 0.0)) bad("quat");
    }
    for (const char* a : {"euler", "axisangle"})
      if (attr(e, a)) {
        const auto v = numbers(e, a, 3, 4);
        const double angle = std::string(a) == "euler" ? std::abs(v[0]) + std::abs(v[1]) + std::abs(v[2]) : v.back();
        if (angle != 0.0) bad(a);
      }
    if (attr(e, "xyaxes")) {
      const auto v = numbers(e, "xyaxes", 6, 6);
      if (!(v[0] > 0 && v[1] == 0 && v[2] == 0 && v[3] == 0 && v[4] > 0 && v[5] == 0)) bad("xyaxes");
    }
    if (attr(e, "zaxis")) {
      const auto v = numbers(e, "zaxis", 3, 3);
      if (!(v[0] == 0 && v[1] == 0 && v[2] > 0)) bad("zaxis");
    }
  }

  // ---- settings -------------------------------------------------------------
  void compiler(const XMLElement* e) {
    if (const char* c = e->Attribute("coordinate"); c && std::string(c) != "local")
      fail(e, fmt::format("coordinate=\"{}\": expected local coordinates", c));
    if (const char* g = e->Attribute("inertiafromgeom")) {
      const std::string s = g;
      if (s != "auto" && s != "true" && s != "false") fail(e, fmt::format("inertiafromgeom=\"{}\": expected auto, true or false", s));
      inertia_from_geom_ = s;
    }
    for (const char* a : {"boundmass", "boundinertia", "settotalmass"})
      if (number(e, a, 0.0) > 0.0) fail(e, fmt::format("{}: changes the masses: expected the modelled masses unchanged", a));
    if (flag(e, "balanceinertia", false)) fail(e, "balanceinertia=\"true\": changes the inertias");
    if (const char* a = e->Attribute("autolimits")) autolimits_ = std::string(a) != "false";
  }

  void option(const XMLElement* e) {
    tree_.gravity = vec3(e, "gravity", tree_.gravity);
    for (const char* a : {"viscosity", "density"})
      if (number(e, a, 0.0) != 0.0) fail(e, fmt::format("{}: fluid forces are not modelled: expected 0", a));
    require_zero(e, "wind", "fluid forces are not modelled");
    if (const char* c = e->Attribute("collision")) predefined_only_ = std::string(c) == "predefined";
    for (const XMLElement* f = e->FirstChildElement("flag"); f; f = f->NextSiblingElement("flag")) {
      const auto off = [&](const char* a) { const char* v = f->Attribute(a); return v && std::string(v) == "disable"; };
      if (off("contact") || off("constraint")) contacts_enabled_ = false;
      if (off("gravity")) fail(f, "gravity=\"disable\": expected gravity on (or gravity=\"0 0 0\" in <option>)");
      if (off("passive")) fail(f, "passive=\"disable\": switches the joint springs and dampers off; not modelled");
    }
  }

  void defaults(const XMLElement* e, bool top) {
    if (!top) fail(e, "nested default classes are not imported (only the top-level <default>)");
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string(c->Name()) == "default") defaults(c, false);
      auto& map = defaults_[c->Name()];
      for (const tinyxml2::XMLAttribute* a = c->FirstAttribute(); a; a = a->Next()) map[a->Name()] = a->Value();
    }
  }

  void actuators(const XMLElement* e) {
    for (const XMLElement* a = e->FirstChildElement(); a; a = a->NextSiblingElement())
      if (std::string(a->Name()) != "motor")
        fail(a, "only <motor> actuators (no force at zero control) are imported: servos change the passive dynamics");
  }

  void contact(const XMLElement* e) {
    for (const XMLElement* c = e->FirstChildElement("pair"); c; c = c->NextSiblingElement("pair")) ++tree_.contact_pairs;
  }

  // ---- the body tree --------------------------------------------------------
  void world(const XMLElement* w) {
    for (const XMLElement* e = w->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "body") body(e, -1, Vec3::Zero());
      else if (tag == "geom" || tag == "site") static_item(e, Vec3::Zero());
      else if (tag != "camera" && tag != "light") fail(e, "not part of the imported MJCF subset");
    }
  }

  // A geom or site fixed in the world (or in a jointless body at `offset`).
  void static_item(const XMLElement* e, const Vec3& offset) {
    no_class(e);
    const bool geom = std::string(e->Name()) == "geom";
    if (geom) count_contact(e);
    if (named_like(e->Attribute("name"), "target")) tree_.target = offset + item_position(e);
  }

  Vec3 item_position(const XMLElement* e) const {
    const auto ft = numbers(e, "fromto", 6, 6);
    if (!ft.empty()) return 0.5 * (Vec3(ft[0], ft[1], ft[2]) + Vec3(ft[3], ft[4], ft[5]));
    return vec3(e, "pos", Vec3::Zero());
  }

  void count_contact(const XMLElement* g) {
    if (number(g, "contype", 1.0) != 0.0 || number(g, "conaffinity", 1.0) != 0.0) ++tree_.contact_geoms;
  }

  // `parent`: the hinge that moves this body (-1: static); `offset`: the body's
  // parent frame origin in that hinge's frame (a jointless massless body between them).
  void body(const XMLElement* e, int parent, const Vec3& offset) {
    no_class(e);
    require_identity_frame(e, "a rotated body frame");
    const Vec3 pos = offset + vec3(e, "pos", Vec3::Zero());
    const std::string name = e->Attribute("name") ? e->Attribute("name") : fmt::format("body_line_{}", e->GetLineNum());
    std::vector<const XMLElement*> joints;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "joint") joints.push_back(c);
      else if (tag == "freejoint") fail(c, "a free joint: this engine has hinge joints only");
      else if (tag != "inertial" && tag != "geom" && tag != "site" && tag != "camera" && tag != "light" && tag != "body")
        fail(c, "not part of the imported MJCF subset");
    }
    if (joints.empty()) {
      jointless_body(e, parent, pos);
      return;
    }
    const int first = static_cast<int>(tree_.hinges.size());
    for (std::size_t k = 0; k < joints.size(); ++k) {
      MjcfHinge h = hinge(joints[k], name);
      h.parent = k == 0 ? parent : first + static_cast<int>(k) - 1;
      h.origin = k == 0 ? pos : Vec3::Zero();
      tree_.hinges.push_back(h);
    }
    MjcfHinge& last = tree_.hinges.back();
    const int last_index = static_cast<int>(tree_.hinges.size()) - 1;
    body_inertia(e, last);
    if (!(last.inertia.mass > 0.0))
      fail(e, "a moving body without mass: expected an <inertial> with mass > 0 or a geom with mass");
    // The tip: a named site or geom; else this body's geom, when it is the last body.
    const XMLElement* fallback = nullptr;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag != "geom" && tag != "site") continue;
      no_class(c);
      if (tag == "geom") count_contact(c);
      if (named_like(c->Attribute("name"), "tip")) {
        const bool site = tag == "site";
        if (tip_named_ && !(site && !tree_.tip_is_site)) continue;  // sites take precedence; the first of a kind wins
        tip_named_ = true;
        set_tip(last_index, item_position(c), c, site);
      }
      if (tag == "geom" && (!fallback || number(c, "mass", 1.0) > 0.0)) fallback = c;
    }
    if (fallback) last_geom_ = {last_index, item_position(fallback), fallback->Attribute("name")
                                                                          ? fallback->Attribute("name")
                                                                          : std::string()};
    else last_geom_ = {last_index, last.inertia.com, std::string()};
    for (const XMLElement* c = e->FirstChildElement("body"); c; c = c->NextSiblingElement("body"))
      body(c, last_index, Vec3::Zero());
  }

  void jointless_body(const XMLElement* e, int parent, const Vec3& pos) {
    if (parent >= 0) {
      MjcfHinge scratch;
      body_inertia(e, scratch);
      if (scratch.inertia.mass > 0.0)
        fail(e, "a body with mass but no joint (welded to its parent): expected a <joint> or no mass");
    }
    if (parent < 0 && named_like(e->Attribute("name"), "target")) tree_.target = pos;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Name();
      if (tag == "body") body(c, parent, pos);
      else if (parent < 0 && (tag == "geom" || tag == "site")) static_item(c, pos);
      else if (tag == "geom") count_contact(c);
    }
  }

  void set_tip(int hinge, const Vec3& at, const XMLElement* e, bool site) {
    tree_.tip_hinge = hinge;
    tree_.tip_offset = at;
    tree_.tip_is_site = site;
    tree_.tip_name = e->Attribute("name");
  }

  void finish_tip() {
    if (tree_.hinges.empty()) throw InputError(fmt::format("{}: no body with a hinge joint: expected a whip", source_));
    if (tip_named_) return;
    tree_.tip_hinge = last_geom_.hinge;
    tree_.tip_offset = last_geom_.at;
    tree_.tip_name = last_geom_.name;
    tree_.tip_is_site = false;
  }

  MjcfHinge hinge(const XMLElement* j, const std::string& body_name) const {
    no_class(j);
    const char* type = attr(j, "type");
    if (type && std::string(type) != "hinge")
      fail(j, fmt::format("joint type \"{}\": this engine has hinge joints only{}", type,
                          std::string(type) == "ball" ? " in MJCF files (a ball shoulder is exported, not read back)" : ""));
    MjcfHinge h;
    h.body = body_name;
    h.joint = j->Attribute("name") ? j->Attribute("name") : fmt::format("joint_line_{}", j->GetLineNum());
    require_zero(j, "pos", "a joint away from its body's origin is not imported: expected pos=\"0 0 0\"");
    const Vec3 axis = vec3(j, "axis", Vec3(0.0, 0.0, 1.0));
    if (!(axis.norm() > 0.0)) fail(j, "axis=\"0 0 0\": expected a nonzero axis");
    h.axis = axis.normalized();
    h.stiffness = number(j, "stiffness", 0.0);
    h.damping = number(j, "damping", 0.0);
    if (h.stiffness < 0.0) fail(j, fmt::format("stiffness {}: expected >= 0", h.stiffness));
    if (h.damping < 0.0) fail(j, fmt::format("damping {}: expected >= 0", h.damping));
    require_zero(j, "armature", "rotor inertia (armature) is not modelled: expected 0");
    require_zero(j, "frictionloss", "dry friction is not modelled: expected 0");
    require_zero(j, "springref", "springs rest at q = 0 in this engine: expected 0");
    require_zero(j, "ref", "joint angles are measured from the model's pose: expected 0");
    require_zero(j, "springdamper", "expected stiffness and damping instead");
    const char* limited = attr(j, "limited");
    const bool has_range = attr(j, "range") != nullptr;
    if ((limited && std::string(limited) == "true") ||
        ((!limited || std::string(limited) == "auto") && has_range && autolimits_))
      fail(j, "joint limits are not modelled: expected limited=\"false\" (or no range)");
    return h;
  }

  // The body's inertia (into h.inertia): its <inertial>, or its geoms' (compiler inertiafromgeom).
  void body_inertia(const XMLElement* e, MjcfHinge& h) const {
    const XMLElement* in = e->FirstChildElement("inertial");
    if (in && inertia_from_geom_ != "true") {
      require_identity_frame(in, "a rotated inertial frame");
      h.inertia.mass = number(in, "mass", 0.0);
      h.inertia.com = vec3(in, "pos", Vec3::Zero());
      const auto diag = numbers(in, "diaginertia", 3, 3);
      const auto full = numbers(in, "fullinertia", 6, 6);
      Mat3 I = Mat3::Zero();
      if (!diag.empty()) {
        I.diagonal() = Vec3(diag[0], diag[1], diag[2]);
      } else if (!full.empty()) {
        I << full[0], full[3], full[4], full[3], full[1], full[5], full[4], full[5], full[2];
      } else {
        fail(in, "no diaginertia or fullinertia: expected the rotational inertia");
      }
      for (int k = 0; k < 3; ++k)
        if (I(k, k) == mjcf_inertia_placeholder) I(k, k) = 0.0;  // the exporter's ideal point mass
      if (h.inertia.mass < 0.0 || I.diagonal().minCoeff() < 0.0) fail(in, "negative mass or inertia");
      h.inertia.inertia_com = I;
      return;
    }
    if (inertia_from_geom_ == "false") return;  // no <inertial>: massless, reported by the caller
    std::vector<GeomMass> parts;
    for (const XMLElement* g = e->FirstChildElement("geom"); g; g = g->NextSiblingElement("geom")) {
      const GeomMass p = geom_mass(g);
      if (p.mass > 0.0) parts.push_back(p);
    }
    double m = 0.0;
    Vec3 c = Vec3::Zero();
    for (const GeomMass& p : parts) {
      m += p.mass;
      c += p.mass * p.pos;
    }
    if (!(m > 0.0)) return;
    c /= m;
    Mat3 I = Mat3::Zero();
    for (const GeomMass& p : parts) {
      const Vec3 d = p.pos - c;
      I += p.inertia + p.mass * (d.squaredNorm() * Mat3::Identity() - d * d.transpose());  // parallel axes
    }
    h.inertia.mass = m;
    h.inertia.com = c;
    h.inertia.inertia_com = I;
    h.sphere_radius = parts.size() == 1 ? parts[0].sphere_radius : -1.0;
  }

  GeomMass geom_mass(const XMLElement* g) const {
    GeomMass p;
    const char* mass_attr = attr(g, "mass");
    if (mass_attr && number(g, "mass", 0.0) == 0.0) return p;
    const std::string type = attr(g, "type") ? attr(g, "type") : "sphere";
    const auto size = numbers(g, "size", 0, 3);
    const auto ft = numbers(g, "fromto", 6, 6);
    const auto need = [&](std::size_t n) {
      if (size.size() < n && !(ft.size() == 6 && size.size() + 1 >= n))
        fail(g, fmt::format("size: expected {} number(s) for a {}", n, type));
    };
    Vec3 axis = Vec3::UnitZ();
    double half = 0.0;
    p.pos = vec3(g, "pos", Vec3::Zero());
    if (!ft.empty()) {
      if (type != "capsule" && type != "cylinder") fail(g, fmt::format("fromto on a {} with mass is not imported", type));
      const Vec3 a(ft[0], ft[1], ft[2]), b(ft[3], ft[4], ft[5]);
      if (!((b - a).norm() > 0.0)) fail(g, "fromto with equal ends");
      axis = (b - a).normalized();
      half = 0.5 * (b - a).norm();
      p.pos = 0.5 * (a + b);
    } else {
      require_identity_frame(g, "a rotated geom with mass");
    }
    double volume = 0.0;
    Vec3 principal = Vec3::Zero();  // in the geom frame, z along `axis`
    if (type == "sphere") {
      need(1);
      const double r = size[0];
      volume = 4.0 / 3.0 * pi * r * r * r;
      p.sphere_radius = r;
    } else if (type == "capsule" || type == "cylinder") {
      need(2);
      const double r = size[0];
      if (ft.empty()) half = size[1];
      const double height = 2.0 * half;
      volume = pi * r * r * height + (type == "capsule" ? 4.0 / 3.0 * pi * r * r * r : 0.0);
    } else if (type == "box" || type == "ellipsoid") {
      need(3);
      volume = type == "box" ? 8.0 * size[0] * size[1] * size[2] : 4.0 / 3.0 * pi * size[0] * size[1] * size[2];
    } else {
      fail(g, fmt::format("geom type \"{}\" with mass: expected sphere, capsule, cylinder, box or ellipsoid (or mass=\"0\")", type));
    }
    const double density = number(g, "density", 1000.0);
    p.mass = mass_attr ? number(g, "mass", 0.0) : density * volume;
    if (p.mass < 0.0) fail(g, "negative mass");
    const double m = p.mass;
    if (type == "sphere") {
      principal.setConstant(0.4 * m * size[0] * size[0]);
    } else if (type == "cylinder") {
      const double r = size[0], H = 2.0 * half;
      principal = Vec3(m * (3 * r * r + H * H) / 12, m * (3 * r * r + H * H) / 12, m * r * r / 2);
    } else if (type == "capsule") {  // cylinder plus two hemispheres, masses by volume
      const double r = size[0], H = 2.0 * half;
      const double ms = m * 4 * r / (4 * r + 3 * H), mc = m - ms;
      const double perp = mc * (3 * r * r + H * H) / 12 + 0.4 * ms * r * r + ms * H * (3 * r + 2 * H) / 8;
      principal = Vec3(perp, perp, mc * r * r / 2 + 0.4 * ms * r * r);
    } else if (type == "box") {
      const double a = size[0], b = size[1], c = size[2];
      principal = Vec3(m * (b * b + c * c) / 3, m * (a * a + c * c) / 3, m * (a * a + b * b) / 3);
    } else {  // ellipsoid
      const double a = size[0], b = size[1], c = size[2];
      principal = Vec3(m * (b * b + c * c) / 5, m * (a * a + c * c) / 5, m * (a * a + b * b) / 5);
    }
    // Axisymmetric about `axis` (or unrotated): I = perp 1 + (axial - perp) u u^T.
    if (axis == Vec3::UnitZ())
      p.inertia = principal.asDiagonal();
    else
      p.inertia = principal.x() * Mat3::Identity() + (principal.z() - principal.x()) * axis * axis.transpose();
    return p;
  }

  struct LastGeom {
    int hinge = -1;
    Vec3 at = Vec3::Zero();
    std::string name;
  };

  std::string source_;
  MjcfTree tree_;
  std::map<std::string, std::map<std::string, std::string>> defaults_;
  std::string inertia_from_geom_ = "auto";
  bool autolimits_ = true;  // MuJoCo 2.2.2's default
  bool contacts_enabled_ = true, predefined_only_ = false, tip_named_ = false;
  LastGeom last_geom_;
};

}  // namespace

MjcfTree parse_mjcf_tree(const std::string& xml, const std::string& source) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
    throw InputError(fmt::format("{}:{}: malformed XML ({}): expected an MJCF document", source, doc.ErrorLineNum(),
                                 doc.ErrorStr()));
  return Parser(source).run(doc);
}

}  // namespace whip
