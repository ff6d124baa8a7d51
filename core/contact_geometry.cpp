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

ContactModel whip_contact_model(const Model& model, double radius, double link_radius, const Vec3* target,
                                double target_radius) {
  ContactModel c;
  const std::vector<int>& nodes = model.summary.node_bodies;
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const int b = nodes[k];
    const Vec3 mass_at = model.inertia[static_cast<std::size_t>(b)].com;  // the node mass in its body's frame
    ContactGeom link;
    link.shape = ContactGeom::Shape::capsule;
    link.body = b;
    link.pos = 0.5 * mass_at;
    link.half_length = 0.5 * mass_at.norm();
    if (link.half_length > 0.0 && link_radius > 0.0) {
      link.axis = mass_at.normalized();
      link.radius = link_radius;
      link.name = fmt::format("link{}", k + 1);
      c.geoms.push_back(link);
    }
    ContactGeom node;
    node.body = b;
    node.pos = mass_at;
    node.radius = radius;
    node.name = fmt::format("node{}", k + 1);
    c.geoms.push_back(node);
  }
  if (target && target_radius > 0.0) {
    ContactGeom t;
    t.body = -1;
    t.pos = *target;
    t.radius = target_radius;
    t.name = "target";
    c.geoms.insert(c.geoms.begin(), t);
  }
  c.finalize(model);
  return c;
}

}  // namespace whip
