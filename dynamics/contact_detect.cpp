#include "dynamics/contact_detect.hpp"

#include <algorithm>
#include <cmath>

namespace whip {
namespace {

constexpr double min_val = 1e-15;  // MuJoCo's mjMINVAL

double clamp1(double x) { return x > 1.0 ? 1.0 : (x < -1.0 ? -1.0 : x); }

struct WorldGeom {
  Vec3 pos, z;  // centre and frame z axis (a capsule's axis)
};

WorldGeom world_geom(const ContactGeom& g, const Data& data) {
  if (g.body < 0) return {g.pos, g.shape == ContactGeom::Shape::capsule ? g.axis : Vec3::UnitZ()};
  const std::size_t b = static_cast<std::size_t>(g.body);
  const Mat3& R = data.world_rotation[b];
  return {data.world_position[b] + R * g.pos, R * (g.shape == ContactGeom::Shape::capsule ? g.axis : Vec3::UnitZ())};
}

}  // namespace

Mat3 contact_frame(const Vec3& normal) {
  Mat3 f;
  const double len = normal.norm();
  const Vec3 n = len < min_val ? Vec3::UnitX() : Vec3(normal / len);
  Vec3 y = (n.y() < 0.5 && n.y() > -0.5) ? Vec3::UnitY() : Vec3::UnitZ();
  y -= n.dot(y) * n;
  y.normalize();
  f.row(0) = n.transpose();
  f.row(1) = y.transpose();
  f.row(2) = n.cross(y).transpose();
  return f;
}

// _SphereSphere (engine_collision_primitive.c): depth, normal p1 -> p2 (the
// cross product of the z axes when the centres coincide), position midway.
int sphere_sphere(const Vec3& p1, double r1, const Vec3& p2, double r2, const Vec3& z1, const Vec3& z2, Contact* out) {
  const double cdist = (p2 - p1).norm();
  if (cdist > r1 + r2) return 0;  // margin 0
  out->dist = cdist - r1 - r2;
  Vec3 n = p2 - p1;
  if (cdist < min_val) {
    n = z1.cross(z2);
    const double l = n.norm();
    n = l < min_val ? Vec3::UnitX() : Vec3(n / l);
  } else {
    n /= cdist;
  }
  out->pos = p1 + (r1 + out->dist / 2) * n;
  out->frame = contact_frame(n);
  return 1;
}

int sphere_capsule(const Vec3& p1, double r1, const Vec3& p2, const Vec3& axis2, double half2, double r2,
                   const Vec3& z1, Contact* out) {
  const Vec3 a = axis2 * half2;
  const double x = clamp1(a.dot(p1 - p2) / a.dot(a));
  return sphere_sphere(p1, r1, p2 + x * a, r2, z1, axis2, out);
}

// mjc_CapsuleCapsule: the closest points of the two segments (clipped), or,
// for parallel axes, the four end-point projections, up to two contacts.
int capsule_capsule(const Vec3& p1, const Vec3& axis1, double half1, double r1, const Vec3& p2, const Vec3& axis2,
                    double half2, double r2, Contact* out) {
  const Vec3 a1 = axis1 * half1, a2 = axis2 * half2, dif = p1 - p2;
  const double ma = a1.dot(a1), mb = -a1.dot(a2), mc = a2.dot(a2), u = -a1.dot(dif), v = a2.dot(dif);
  const double det = ma * mc - mb * mb;
  if (std::abs(det) >= min_val) {
    double x1 = (mc * u - mb * v) / det, x2 = (ma * v - mb * u) / det;
    if (x1 > 1) {
      x1 = 1;
      x2 = (v - mb) / mc;
    } else if (x1 < -1) {
      x1 = -1;
      x2 = (v + mb) / mc;
    }
    if (x2 > 1) {
      x2 = 1;
      x1 = clamp1((u - mb) / ma);
    } else if (x2 < -1) {
      x2 = -1;
      x1 = clamp1((u + mb) / ma);
    }
    return sphere_sphere(p1 + x1 * a1, r1, p2 + x2 * a2, r2, axis1, axis2, out);
  }
  // Parallel: the ends of capsule 1 against capsule 2, then (fewer than two found) the reverse.
  int n = 0;
  for (const double s : {1.0, -1.0}) {
    const double x2 = clamp1((v - s * mb) / mc);
    n += sphere_sphere(p1 + s * a1, r1, p2 + x2 * a2, r2, axis1, axis2, out + n);
  }
  for (const double s : {1.0, -1.0}) {
    if (n >= 2) return n;
    const double x1 = clamp1((u - s * mb) / ma);
    n += sphere_sphere(p1 + x1 * a1, r1, p2 + s * a2, r2, axis1, axis2, out + n);
  }
  return n;
}

bool detect_contacts(const ContactModel& c, const Data& data, std::vector<Contact>& out) {
  out.clear();
  const std::size_t capacity = static_cast<std::size_t>(c.settings.max_contacts);
  bool complete = true;
  Contact found[4];
  for (const ContactModel::BodyPair& bp : c.body_pairs) {
    const auto centre = [&](int b) {
      const Vec3& local = c.bound_centre[static_cast<std::size_t>(b + 1)];
      if (b < 0) return local;
      return Vec3(data.world_position[static_cast<std::size_t>(b)] + data.world_rotation[static_cast<std::size_t>(b)] * local);
    };
    const double reach = c.bound_radius[static_cast<std::size_t>(bp.b1 + 1)] + c.bound_radius[static_cast<std::size_t>(bp.b2 + 1)];
    if ((centre(bp.b2) - centre(bp.b1)).squaredNorm() > reach * reach) continue;
    for (int k = bp.first; k < bp.first + bp.count; ++k) {
      const auto& pr = c.pairs[static_cast<std::size_t>(k)];
      const ContactGeom& g1 = c.geoms[static_cast<std::size_t>(pr[0])];
      const ContactGeom& g2 = c.geoms[static_cast<std::size_t>(pr[1])];
      const WorldGeom w1 = world_geom(g1, data), w2 = world_geom(g2, data);
      if ((w2.pos - w1.pos).norm() > g1.rbound() + g2.rbound()) continue;  // mj_collideGeoms' bounding spheres
      int n = 0;
      if (g1.shape == ContactGeom::Shape::sphere && g2.shape == ContactGeom::Shape::sphere)
        n = sphere_sphere(w1.pos, g1.radius, w2.pos, g2.radius, w1.z, w2.z, found);
      else if (g1.shape == ContactGeom::Shape::sphere)
        n = sphere_capsule(w1.pos, g1.radius, w2.pos, w2.z, g2.half_length, g2.radius, w1.z, found);
      else
        n = capsule_capsule(w1.pos, w1.z, g1.half_length, g1.radius, w2.pos, w2.z, g2.half_length, g2.radius, found);
      for (int i = 0; i < n; ++i) {
        if (!(found[i].dist < 0.0)) continue;  // MuJoCo excludes dist >= margin - gap = 0
        if (out.size() >= capacity) {
          complete = false;
          continue;
        }
        found[i].geom1 = pr[0];
        found[i].geom2 = pr[1];
        found[i].body1 = g1.body;
        found[i].body2 = g2.body;
        out.push_back(found[i]);
      }
    }
  }
  return complete;
}

}  // namespace whip
