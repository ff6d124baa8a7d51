// MjcfTree -> ModelConfig: recognises the arm (0, 2 or 4 hinges at the
// conventions' axes, docs/conventions.md) and the whip (point masses or solid
// spheres on massless links, one hinge per node planar, two spatial) that
// core/builders.hpp builds, so that an imported model runs every task and
// analysis. Anything else is an InputError naming the joint or body.
#include "core/io/mjcf_import.hpp"
#include "core/constants.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/model_file.hpp"

namespace whip {
namespace {

constexpr double kTol = 1e-12;  // for axes and positions that must sit on the conventions' lines
const Vec3 kPlanarAxis(0.0, -1.0, 0.0);

class Recogniser {
 public:
  Recogniser(const MjcfTree& tree, const std::string& source) : t_(tree), h_(tree.hinges), source_(source) {}

  ModelConfig run(const std::optional<int>& arm_joints) {
    for (std::size_t i = 0; i < h_.size(); ++i)
      if (h_[i].parent != static_cast<int>(i) - 1)
        fail(static_cast<int>(i), "branches the tree: expected one chain of bodies (the arm, then the whip)");
    if ((t_.gravity - Vec3(0.0, 0.0, -standard_gravity)).norm() != 0.0)
      throw InputError(fmt::format("{}: <option gravity=\"{} {} {}\">: expected 0 0 -9.81 (the engine's gravity)", source_,
                                   t_.gravity.x(), t_.gravity.y(), t_.gravity.z()));
    const int K = arm_joints ? *arm_joints : named_arm_joints();
    if (K != 0 && K != 2 && K != 4)
      throw InputError(fmt::format("{}: {} arm joints{}: expected 0, 2 (planar arm) or 4 (spatial arm)", source_, K,
                                   arm_joints ? " (given)" : " (hinges in bodies named like an arm); state the arm's joint count"));
    if (K >= static_cast<int>(h_.size()))
      throw InputError(fmt::format("{}: {} arm joints and {} hinges in all: expected a whip after the arm", source_, K,
                                   h_.size()));
    ModelConfig c;
    c.arm = K == 0 ? ArmKind::none : (K == 2 ? ArmKind::planar : ArmKind::spatial);
    if (K > 0) arm(c, K);
    whip(c, K);
    c.target = t_.target;
    c.description = fmt::format("MJCF model '{}'", t_.model_name);
    c.whip.validate();
    return c;
  }

 private:
  [[noreturn]] void fail(int i, const std::string& why) const {
    const MjcfHinge& h = h_[static_cast<std::size_t>(i)];
    throw InputError(fmt::format("{}: joint '{}' (body '{}'): {}", source_, h.joint, h.body, why));
  }
  static std::string str(const Vec3& v) { return fmt::format("({:g}, {:g}, {:g})", v.x(), v.y(), v.z()); }

  int named_arm_joints() const {
    int k = 0;
    while (k < static_cast<int>(h_.size())) {
      std::string b = h_[static_cast<std::size_t>(k)].body;
      for (char& ch : b) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      if (b.find("arm") == std::string::npos) break;
      ++k;
    }
    return k;
  }

  const MjcfHinge& at(int i) const { return h_[static_cast<std::size_t>(i)]; }

  void axis(int i, const Vec3& want, const char* role) const {
    if ((at(i).axis - want).norm() > kTol)
      fail(i, fmt::format("axis {}: expected {} for {} (docs/conventions.md)", str(at(i).axis), str(want), role));
  }
  // A point (0, 0, -d), d >= 0; returns d.
  double below(int i, const Vec3& p, const char* what) const {
    if (std::abs(p.x()) > kTol || std::abs(p.y()) > kTol || p.z() > kTol)
      fail(i, fmt::format("{} at {}: expected (0, 0, -d) with d >= 0", what, str(p)));
    return -p.z();
  }
  void massless(int i) const {
    if (at(i).inertia.mass != 0.0) fail(i, "carries mass: expected the massless frame between hinges at one point");
  }
  void unsprung(int i, const char* role) const {
    if (at(i).stiffness != 0.0 || at(i).damping != 0.0)
      fail(i, fmt::format("stiffness {} and damping {}: expected 0 for {}", at(i).stiffness, at(i).damping, role));
  }
  void at_parent_origin(int i) const {
    if (!at(i).origin.isZero(0.0)) fail(i, fmt::format("origin {}: expected the previous hinge's point", str(at(i).origin)));
  }
  Vec3 limb(int i, double& mass, double& com) const {
    const Inertia& I = at(i).inertia;
    if (!(I.mass > 0.0)) fail(i, "a limb without mass");
    const Mat3& J = I.inertia_com;
    if (!(J - Mat3(J.diagonal().asDiagonal())).isZero(0.0))
      fail(i, "a limb inertia with products of inertia: expected principal axes along the limb (diaginertia)");
    mass = I.mass;
    com = below(i, I.com, "the centre of mass");
    return J.diagonal();
  }

  void arm(ModelConfig& c, int K) {
    ArmSpec& a = c.arm_spec;
    if (K == 4) {
      axis(0, kPlanarAxis, "shoulder J1");
      axis(1, Vec3(-1.0, 0.0, 0.0), "shoulder J2");
      axis(2, Vec3(0.0, 0.0, 1.0), "shoulder J3");
      massless(0);
      massless(1);
      at_parent_origin(1);
      at_parent_origin(2);
    } else {
      axis(0, kPlanarAxis, "the planar shoulder");
    }
    if (!at(0).origin.isZero(kTol)) fail(0, fmt::format("origin {}: expected the shoulder at the world origin", str(at(0).origin)));
    const int upper = K - 2, elbow = K - 1;
    axis(elbow, kPlanarAxis, "the elbow");
    for (int i = 0; i < K; ++i) unsprung(i, "an arm joint (the controller drives the arm)");
    a.upper_inertia = limb(upper, a.upper_mass, a.upper_com);
    a.fore_inertia = limb(elbow, a.fore_mass, a.fore_com);
    a.upper_length = below(elbow, at(elbow).origin, "the elbow");
    a.fore_length = below(K, at(K).origin, "the hand (the whip's first joint)");
    try {
      a.validate();
    } catch (const InputError& e) {
      fail(elbow, e.what());
    }
  }

  void whip(ModelConfig& c, int K) {
    const int n = static_cast<int>(h_.size());
    const bool spatial = (at(K).axis - Vec3(1.0, 0.0, 0.0)).norm() <= kTol;
    const int per_node = spatial ? 2 : 1;
    if ((n - K) % per_node != 0) fail(n - 1, "a spatial whip node needs two hinges, (1,0,0) then (0,-1,0)");
    WhipSpec& w = c.whip;
    w.spatial = spatial;
    const int nodes = (n - K) / per_node;
    std::vector<double> radius;
    double previous = 0.0;  // the previous node's link length
    for (int k = 0; k < nodes; ++k) {
      const int first = K + per_node * k, b = first + per_node - 1;
      if (spatial) {
        axis(first, Vec3(1.0, 0.0, 0.0), "a spatial node's first hinge");
        massless(first);
        at_parent_origin(b);
        if (at(first).stiffness != at(b).stiffness || at(first).damping != at(b).damping)
          fail(first, "another stiffness or damping than its node's second hinge: expected one k and b per node");
      }
      axis(b, kPlanarAxis, spatial ? "a spatial node's second hinge" : "a planar whip node");
      if (k > 0 || K == 0) {
        const double d = below(first, at(first).origin, "the node's joint");
        if (std::abs(d - previous) > kTol * std::max(1.0, previous))
          fail(first, fmt::format("at {:g} m from the previous joint, whose mass is at {:g} m: expected massless links "
                                  "from mass to joint", d, previous));
      }
      if (k == 0 && K > 0) unsprung(first, "the handle, free on the arm");
      const Inertia& I = at(b).inertia;
      const double l = below(b, I.com, "the node mass");
      if (!(l > 0.0)) fail(b, "the node mass sits on its joint: expected a link length > 0");
      const Mat3& J = I.inertia_com;
      const double iso = J(0, 0);
      if (!(J - iso * Mat3::Identity()).isZero(kTol * std::max(iso, 1e-300)) || iso < 0.0)
        fail(b, fmt::format("node inertia diag({:g}, {:g}, {:g}): expected a point mass or a solid sphere (equal "
                            "principal inertias)", J(0, 0), J(1, 1), J(2, 2)));
      radius.push_back(at(b).sphere_radius >= 0.0 ? at(b).sphere_radius : std::sqrt(iso / (0.4 * I.mass)));
      w.mass.push_back(I.mass);
      w.length.push_back(l);
      w.stiffness.push_back(at(b).stiffness);
      w.damping.push_back(at(b).damping);
      previous = l;
    }
    if (K > 0 && nodes > 1) {  // the handle's spring is not used on the arm; keep the whip's own value
      w.stiffness[0] = w.stiffness[1];
      w.damping[0] = w.damping[1];
    }
    w.node_radius = radius[0];
    for (int k = 1; k < nodes; ++k)
      if (std::abs(radius[static_cast<std::size_t>(k)] - radius[0]) > 1e-9 * radius[0])
        fail(K + per_node * k + per_node - 1,
             fmt::format("node sphere radius {:g} m, node 1's {:g} m: expected one radius for all nodes",
                         radius[static_cast<std::size_t>(k)], radius[0]));
    const int last = n - 1;
    if (t_.tip_hinge != last)
      throw InputError(fmt::format("{}: the tip '{}' is not on the last node: expected a site or geom named like "
                                   "\"tip\" on body '{}'", source_, t_.tip_name, at(last).body));
    if ((t_.tip_offset - at(last).inertia.com).norm() > kTol)
      throw InputError(fmt::format("{}: the tip '{}' at {} is not at the last node's mass {}: expected the tip at the "
                                   "whip's end", source_, t_.tip_name, str(t_.tip_offset), str(at(last).inertia.com)));
  }

  const MjcfTree& t_;
  const std::vector<MjcfHinge>& h_;
  std::string source_;
};

}  // namespace

MjcfImport import_mjcf(const std::string& xml, const std::string& source, const MjcfImportOptions& options) {
  MjcfImport r;
  r.tree = parse_mjcf_tree(xml, source);
  const int geoms = r.tree.contact_geoms, pairs = r.tree.contact_pairs;
  if (geoms + pairs > 0) {
    const std::string what = fmt::format("{}: contacts dropped ({} colliding geoms, {} contact pairs): this engine "
                                         "models no contacts", source, geoms, pairs);
    if (options.strict) throw InputError(what + " (a strict import)");
    r.warning = "warning: " + what + "; a strict import makes this an error";
  }
  r.config = Recogniser(r.tree, source).run(options.arm_joints);
  for (const MjcfHinge& h : r.tree.hinges) r.joint_names.push_back(h.joint);
  return r;
}

MjcfImport load_mjcf_file(const std::string& path, const MjcfImportOptions& options) {
  return import_mjcf(read_model_text(path), path, options);
}

}  // namespace whip
