#include "core/contact_geometry.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "core/error.hpp"

namespace whip {
namespace {

// MuJoCo 2.2.2 mj_contactFilter (engine_collision_driver.c): 1 discards the pair.
bool filtered(const ContactModel& c, const std::vector<int>& parent, const ContactGeom& g1, const ContactGeom& g2) {
  if (!(g1.contype & g2.conaffinity) && !(g2.contype & g1.conaffinity)) return true;
  if (g1.body == g2.body) return true;
  const bool both_moving = g1.body >= 0 && g2.body >= 0;  // the parent filter skips the world
  if (both_moving && (parent[static_cast<std::size_t>(g1.body)] == g2.body ||
                      parent[static_cast<std::size_t>(g2.body)] == g1.body))
    return true;
  for (const auto& e : c.excluded)
    if ((e.first == g1.body && e.second == g2.body) || (e.first == g2.body && e.second == g1.body)) return true;
  return false;
}

}  // namespace

void ContactModel::finalize(const Model& model) {
  const std::vector<int>& parent = filter_parent.empty() ? model.parent : filter_parent;
  if (static_cast<int>(parent.size()) != model.nv)
    throw InputError(fmt::format("contact filter parents: {} entries, expected {}", parent.size(), model.nv));
  for (const ContactGeom& g : geoms)
    if (g.body < -1 || g.body >= model.nv)
      throw InputError(fmt::format("contact geom '{}': body {} is not in the model (0 .. {} or -1)", g.name, g.body,
                                   model.nv - 1));
  pairs.clear();
  body_pairs.clear();
  // Bounding spheres per body: about the mean of its geom centres.
  bound_centre.assign(static_cast<std::size_t>(model.nv + 1), Vec3::Zero());
  bound_radius.assign(static_cast<std::size_t>(model.nv + 1), -1.0);
  std::vector<int> count(static_cast<std::size_t>(model.nv + 1), 0);
  for (const ContactGeom& g : geoms) {
    bound_centre[static_cast<std::size_t>(g.body + 1)] += g.pos;
    ++count[static_cast<std::size_t>(g.body + 1)];
  }
  for (std::size_t b = 0; b < count.size(); ++b)
    if (count[b] > 0) bound_centre[b] /= count[b];
  for (const ContactGeom& g : geoms) {
    const std::size_t b = static_cast<std::size_t>(g.body + 1);
    bound_radius[b] = std::max(bound_radius[b], (g.pos - bound_centre[b]).norm() + g.rbound());
  }
  // Geom pairs grouped by body pair, bodies in MuJoCo's order (the world first).
  for (int b1 = -1; b1 < model.nv; ++b1)
    for (int b2 = b1 + 1; b2 < model.nv; ++b2) {
      BodyPair bp{b1, b2, static_cast<int>(pairs.size()), 0};
      for (int i = 0; i < static_cast<int>(geoms.size()); ++i) {
        if (geoms[static_cast<std::size_t>(i)].body != b1) continue;
        for (int j = 0; j < static_cast<int>(geoms.size()); ++j) {
          const ContactGeom& g1 = geoms[static_cast<std::size_t>(i)];
          const ContactGeom& g2 = geoms[static_cast<std::size_t>(j)];
          if (g2.body != b2 || filtered(*this, parent, g1, g2)) continue;
          // mj_collideGeoms: the geom of the lower type first (sphere before capsule).
          if (g1.shape > g2.shape)
            pairs.push_back({j, i});
          else
            pairs.push_back({i, j});
          ++bp.count;
        }
      }
      if (bp.count > 0) body_pairs.push_back(bp);
    }
}

namespace {

ContactGeom sphere(int body, const Vec3& at, double r, std::string name) {
  ContactGeom g;
  g.body = body;
  g.pos = at;
  g.radius = r;
  g.name = std::move(name);
  return g;
}

// A capsule from `a` to `b` (body frame); none when they coincide or r = 0.
void add_capsule(ContactModel& c, int body, const Vec3& a, const Vec3& b, double r, std::string name) {
  if ((b - a).norm() <= 0.0 || r <= 0.0) return;
  ContactGeom g = sphere(body, 0.5 * (a + b), r, std::move(name));
  g.shape = ContactGeom::Shape::capsule;
  g.axis = (b - a).normalized();
  g.half_length = 0.5 * (b - a).norm();
  c.geoms.push_back(g);
}

}  // namespace

ContactModel whip_contact_model(const Model& model, const WhipGeometry& geometry, const Vec3* target) {
  ContactModel c;
  if (target && geometry.target_radius > 0.0) c.geoms.push_back(sphere(-1, *target, geometry.target_radius, "target"));
  const std::vector<int>& arm = model.summary.arm_bodies;
  for (std::size_t k = 0; k < arm.size() && geometry.arm_radius > 0.0; ++k) {
    const int b = arm[k];
    const Vec3 end = k + 1 < arm.size() ? model.joint_origin[static_cast<std::size_t>(arm[k + 1])] : model.summary.hand_offset;
    c.geoms.push_back(sphere(b, Vec3::Zero(), geometry.arm_radius, fmt::format("arm{}_joint", k + 1)));
    add_capsule(c, b, Vec3::Zero(), end, 0.5 * geometry.arm_radius, fmt::format("arm{}_limb", k + 1));
    if (k + 1 == arm.size()) c.geoms.push_back(sphere(b, end, geometry.arm_radius, "hand"));
  }
  const std::vector<int>& nodes = model.summary.node_bodies;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const int b = nodes[k];
    const Vec3 mass_at = model.inertia[static_cast<std::size_t>(b)].com;  // the node mass in its body's frame
    add_capsule(c, b, Vec3::Zero(), mass_at, geometry.link_radius, fmt::format("link{}", k + 1));
    if (geometry.node_radius > 0.0) c.geoms.push_back(sphere(b, mass_at, geometry.node_radius, fmt::format("node{}", k + 1)));
  }
  c.finalize(model);
  return c;
}

}  // namespace whip
