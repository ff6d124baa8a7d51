#include "core/io/mjcf.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>

#include <fmt/format.h>
#include <tinyxml2.h>

#include "core/error.hpp"
#include "core/joint_configuration.hpp"

namespace whip {
namespace {

bool massless(const Inertia& I) { return I.mass == 0.0 && I.inertia_com.isZero(0.0); }

// The shortest text that parses back (strtod, as MuJoCo reads it) to the same double.
std::string num(double x) { return fmt::format("{}", x); }
std::string vec(const Vec3& v) { return fmt::format("{} {} {}", num(v.x()), num(v.y()), num(v.z())); }

std::vector<std::vector<int>> children_of(const Model& model) {
  std::vector<std::vector<int>> children(static_cast<std::size_t>(model.nv));
  for (int i = 0; i < model.nv; ++i)
    if (model.parent[i] >= 0) children[static_cast<std::size_t>(model.parent[i])].push_back(i);
  return children;
}

std::string body_name(const Model& model, int body) {
  const ModelSummary& s = model.summary;
  const char* arm_names[] = {"upper_arm", "forearm", "hand"};
  for (std::size_t k = 0; k < s.arm_bodies.size() && k < 3; ++k)
    if (body == s.arm_bodies[k]) return arm_names[k];
  for (std::size_t k = 0; k < s.node_bodies.size(); ++k)
    if (s.node_bodies[k] == body) return fmt::format("node_{}", k + 1);
  return fmt::format("body_{}", body);
}

class Writer {
 public:
  Writer(const Model& model, const MjcfOptions& options)
      : m_(model), o_(options), bodies_(mjcf_bodies(model)), children_(children_of(model)) {}

  std::string document() {
    line(0, fmt::format("<mujoco model=\"{}\">", o_.name));
    comment();
    line(1, "<compiler angle=\"radian\" inertiafromgeom=\"false\"/>");
    line(1, fmt::format("<option timestep=\"{}\" integrator=\"Euler\" gravity=\"{}\">", num(o_.timestep),
                        vec(m_.gravity)));
    line(2, fmt::format("<flag contact=\"disable\" energy=\"{}\"/>", o_.energy ? "enable" : "disable"));
    line(1, "</option>");
    line(1, "<default>");
    line(2, "<joint type=\"hinge\" limited=\"false\" armature=\"0\" frictionloss=\"0\"/>");
    line(2, "<geom contype=\"0\" conaffinity=\"0\" rgba=\"0.6 0.4 0.2 1\"/>");
    line(1, "</default>");
    line(1, "<worldbody>");
    if (o_.target) line(2, fmt::format("<site name=\"target\" pos=\"{}\" size=\"0.01\" rgba=\"1 0 0 1\"/>", vec(*o_.target)));
    for (std::size_t b = 0; b < bodies_.size(); ++b)
      if (bodies_[b].parent < 0) body(static_cast<int>(b), 2);
    line(1, "</worldbody>");
    line(0, "</mujoco>");
    return out_.str();
  }

 private:
  void line(int depth, const std::string& text) { out_ << std::string(static_cast<std::size_t>(2 * depth), ' ') << text << '\n'; }

  void comment() {
    std::string text = o_.description.empty() ? std::string("whip model") : o_.description;
    for (std::size_t p = text.find("--"); p != std::string::npos; p = text.find("--")) text.replace(p, 2, "- -");
    line(1, fmt::format("<!-- {} ({} DOF), exported by whip. Joint angles are relative: at q = 0", text, m_.nv));
    line(1, "     every body frame is aligned with its parent's. Springs rest at 0. Ideal point masses carry the");
    line(1, fmt::format("     rotational inertia placeholder {} (the compiler rejects less than 1e-15). -->",
                        num(mjcf_inertia_placeholder)));
  }

  void body(int index, int depth) {
    const MjcfBody& mb = bodies_[static_cast<std::size_t>(index)];
    const int last = mb.body();
    line(depth, fmt::format("<body name=\"{}\" pos=\"{}\">", mb.name, vec(m_.joint_origin[mb.joints.front()])));
    for (int j : mb.joints) {
      const JointKind kind = m_.joint[static_cast<std::size_t>(j)].kind;
      if (kind == JointKind::ball_first)  // one MJCF ball joint: qpos (w, x, y, z), qvel the body rates (x, y, z)
        line(depth + 1, fmt::format("<joint name=\"{}\" type=\"ball\" damping=\"{}\"/>", mjcf_joint_name(m_, j),
                                    num(m_.damping[j])));
      if (kind == JointKind::ball_first || kind == JointKind::ball_second || kind == JointKind::ball_third)
        continue;
      line(depth + 1, fmt::format("<joint name=\"{}\" axis=\"{}\" stiffness=\"{}\" damping=\"{}\"/>",
                                  mjcf_joint_name(m_, j), vec(m_.axis[j]), num(m_.stiffness[j]), num(m_.damping[j])));
    }
    inertial(last, depth + 1);
    if (o_.visual_geoms) geoms(last, depth + 1);
    if (last == m_.tip_body)
      line(depth + 1, fmt::format("<site name=\"tip\" pos=\"{}\" size=\"0.005\" rgba=\"0 0 1 1\"/>", vec(m_.tip_offset)));
    for (std::size_t c = 0; c < bodies_.size(); ++c)
      if (bodies_[c].parent == index) body(static_cast<int>(c), depth + 1);
    line(depth, "</body>");
  }

  void inertial(int b, int depth) {
    const Inertia& I = m_.inertia[b];
    const Mat3& J = I.inertia_com;
    const bool diagonal = (J - Mat3(J.diagonal().asDiagonal())).isZero(0.0);
    std::string rot;
    if (diagonal) {
      Vec3 d = J.diagonal();
      for (int k = 0; k < 3; ++k)
        if (mjcf_inertia_is_placeholder(m_, b, k)) d[k] = mjcf_inertia_placeholder;
      rot = fmt::format("diaginertia=\"{}\"", vec(d));
    } else {
      rot = fmt::format("fullinertia=\"{} {} {} {} {} {}\"", num(J(0, 0)), num(J(1, 1)), num(J(2, 2)), num(J(0, 1)),
                        num(J(0, 2)), num(J(1, 2)));
    }
    line(depth, fmt::format("<inertial pos=\"{}\" mass=\"{}\" {}/>", vec(I.com), num(I.mass), rot));
  }

  // Visual only: a capsule to each child joint (or to the COM of a leaf), a sphere at a node.
  void geoms(int b, int depth) {
    const Inertia& I = m_.inertia[b];
    const auto capsule = [&](const Vec3& to) {
      if (to.norm() > 0.0) line(depth, fmt::format("<geom type=\"capsule\" fromto=\"0 0 0 {}\" size=\"0.004\"/>", vec(to)));
    };
    for (int c : children_[static_cast<std::size_t>(b)]) capsule(m_.joint_origin[c]);
    if (children_[static_cast<std::size_t>(b)].empty()) capsule(I.com);
    const auto& nodes = m_.summary.node_bodies;
    if (std::find(nodes.begin(), nodes.end(), b) != nodes.end()) {
      const double r = m_.summary.node_radius > 0.0 ? m_.summary.node_radius : 0.008;
      line(depth, fmt::format("<geom type=\"sphere\" pos=\"{}\" size=\"{}\"/>", vec(I.com), num(r)));
    }
  }

  const Model& m_;
  const MjcfOptions& o_;
  std::vector<MjcfBody> bodies_;
  std::vector<std::vector<int>> children_;
  std::ostringstream out_;
};

// MuJoCo has no joint with a rotation for its configuration and two rates
// (the direction node: nq = 4, nv = 2, core/direction_node.hpp; a ball joint,
// which has three, is exported as MJCF's ball): such models are not exported,
// so neither the MJCF export nor the MuJoCo bridge takes them.
void check_exportable(const Model& model) {
  if (!mjcf_exportable(model))
    throw InputError(fmt::format("the model has {} direction node(s) (node joint direction), which MJCF has no joint "
                                 "for: expected a model of hinges (node joint hinge2) for MJCF and MuJoCo",
                                 model.direction_nodes));
}

}  // namespace

bool mjcf_exportable(const Model& model) {
  bool exportable = true;
  joints::visit_joint_rules(model, [&](auto rules, const Joint&, int) { exportable = exportable && rules.mjcf; });
  return exportable;
}

void MjcfOptions::validate() const {
  if (!std::isfinite(timestep) || timestep <= 0.0)
    throw InputError(fmt::format("timestep = {}: expected a finite number > 0", timestep));
  if (target && !target->allFinite()) throw InputError("target holds a non-finite value: expected finite coordinates");
}

std::string mjcf_joint_name(const Model& model, int joint) {
  std::string name = model.joint_names[static_cast<std::size_t>(joint)];
  const JointKind kind = model.joint[static_cast<std::size_t>(joint)].kind;
  const bool ball = kind == JointKind::ball_first || kind == JointKind::ball_second || kind == JointKind::ball_third;
  if (ball && name.size() > 2) name.resize(name.size() - 2);  // "<name> x|y|z": the ball joint is "<name>"
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  return name;
}

bool mjcf_inertia_is_placeholder(const Model& model, int body, int k) {
  return model.inertia[body].inertia_com(k, k) < mjcf_inertia_placeholder;
}

std::vector<MjcfBody> mjcf_bodies(const Model& model) {
  check_exportable(model);
  const auto children = children_of(model);
  const auto merges_into_child = [&](int b) {  // b is massless with one child at its own origin
    const auto& c = children[static_cast<std::size_t>(b)];
    return massless(model.inertia[b]) && c.size() == 1 && model.joint_origin[c[0]].isZero(0.0);
  };
  std::vector<MjcfBody> out;
  std::vector<int> group_of(static_cast<std::size_t>(model.nv), -1);
  for (int b = 0; b < model.nv; ++b) {  // parents precede children
    const int p = model.parent[b];
    if (p >= 0 && merges_into_child(p)) {
      const int g = group_of[static_cast<std::size_t>(p)];
      out[static_cast<std::size_t>(g)].joints.push_back(b);
      group_of[static_cast<std::size_t>(b)] = g;
      continue;
    }
    MjcfBody mb;
    mb.parent = p < 0 ? -1 : group_of[static_cast<std::size_t>(p)];
    mb.joints = {b};
    group_of[static_cast<std::size_t>(b)] = static_cast<int>(out.size());
    out.push_back(mb);
  }
  for (MjcfBody& mb : out) {
    if (massless(model.inertia[mb.body()]))
      throw InputError(fmt::format("joint '{}' moves a massless body that MJCF cannot merge: expected mass below every "
                                   "hinge (MuJoCo rejects massless moving bodies)",
                                   model.joint_names[static_cast<std::size_t>(mb.body())]));
    mb.name = body_name(model, mb.body());
  }
  return out;
}

std::string write_mjcf(const Model& model, const MjcfOptions& options) {
  check_exportable(model);
  options.validate();
  std::string xml = Writer(model, options).document();
  // The reader (tinyxml2, also in mjcf_import) refuses elements nested deeper than its limit: a file this
  // program writes must read back (mujoco > worldbody > the body chain > its joint, geom and site elements).
  int depth = 0, deepest = 0;
  for (std::size_t i = 0; i < xml.size(); ++i) {
    if (xml.compare(i, 6, "<body ") == 0) deepest = std::max(deepest, ++depth);
    if (xml.compare(i, 7, "</body>") == 0) depth -= 1;
  }
  if (deepest + 3 >= TINYXML2_MAX_ELEMENT_DEPTH)
    throw InputError(fmt::format("the model's MJCF nests {} bodies: expected at most {} (the XML reader's depth limit "
                                 "{}, so that the file reads back; a planar whip on a fixed pivot of at most {} nodes)",
                                 deepest, TINYXML2_MAX_ELEMENT_DEPTH - 4,
                                 TINYXML2_MAX_ELEMENT_DEPTH, TINYXML2_MAX_ELEMENT_DEPTH - 4));
  return xml;
}

}  // namespace whip
