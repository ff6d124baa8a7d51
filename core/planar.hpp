// Planar spatial algebra in the x-z plane: motion [w; vx; vz], force [n; fx; fz].
// Angles are about -y, so with 2-D coordinates (x, z) this is standard 2-D
// rigid-body algebra: (x, z, -y) is right-handed.
#pragma once
#include <cmath>

#include <Eigen/Core>

namespace whip::planar {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;
using Vec3 = Eigen::Vector3d;  // planar motion or force
using Mat3 = Eigen::Matrix3d;  // planar inertia or transform

inline Vec2 perp(const Vec2& r) { return Vec2(-r.y(), r.x()); }       // w x r = w * perp(r)
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Parent -> child transform for a hinge at `origin` (parent coordinates) turned by q.
struct Transform {
  double c = 1.0, s = 0.0;  // cos q, sin q: child axes in the parent are columns of [c -s; s c]
  Vec2 r = Vec2::Zero();

  Vec2 rotate_in(const Vec2& p) const { return Vec2(c * p.x() + s * p.y(), -s * p.x() + c * p.y()); }   // E p
  Vec2 rotate_out(const Vec2& p) const { return Vec2(c * p.x() - s * p.y(), s * p.x() + c * p.y()); }   // E^T p

  Vec3 apply_motion(const Vec3& m) const {
    const Vec2 v = rotate_in(m.tail<2>() + m[0] * perp(r));  // v + w x r
    return Vec3(m[0], v.x(), v.y());
  }
  Vec3 transpose_apply_force(const Vec3& f) const {
    const Vec2 fo = rotate_out(f.tail<2>());
    return Vec3(f[0] + cross(r, fo), fo.x(), fo.y());
  }
  Mat3 matrix() const {
    Mat3 X;
    const Vec2 pr = rotate_in(perp(r));
    X << 1.0, 0.0, 0.0,  //
        pr.x(), c, s,    //
        pr.y(), -s, c;
    return X;
  }
  // X^T I X with X = [1 0; a E], a = E perp(r), I = [alpha beta^T; beta G]:
  // [alpha + a.(beta + b), (E^T b)^T; E^T b, E^T G E] with b = beta + G a.
  Mat3 transpose_congruence(const Mat3& I) const {
    const Vec2 a = rotate_in(perp(r));
    const Vec2 beta = I.block<2, 1>(1, 0);
    const Mat2 G = I.block<2, 2>(1, 1);
    const Vec2 b = beta + G * a;
    const Vec2 top = rotate_out(b);
    // E^T G E for symmetric G, E = [c s; -s c].
    const double g00 = G(0, 0), g01 = G(0, 1), g11 = G(1, 1);
    const double cc = c * c, ss = s * s, cs = c * s;
    Mat3 out;
    out(0, 0) = I(0, 0) + a.dot(beta + b);
    out(1, 0) = out(0, 1) = top.x();
    out(2, 0) = out(0, 2) = top.y();
    out(1, 1) = cc * g00 - 2.0 * cs * g01 + ss * g11;
    out(2, 2) = ss * g00 + 2.0 * cs * g01 + cc * g11;
    out(1, 2) = out(2, 1) = cs * (g00 - g11) + (cc - ss) * g01;
    return out;
  }
};

// Symmetric 3x3 planar inertia, upper triangle.
struct Sym3 {
  double a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0;
  static Sym3 from(const Mat3& m) { return {m(0, 0), m(0, 1), m(0, 2), m(1, 1), m(1, 2), m(2, 2)}; }
};

// Per-body scratch of the planar passes, kept together for locality.
struct Body {
  double c = 1, s = 0;           // cos q, sin q
  double v[3] = {0, 0, 0};       // body velocity
  double bias[3] = {0, 0, 0};    // velocity-product acceleration c_i
  double p[3] = {0, 0, 0};       // bias / body / subtree force
  double a[3] = {0, 0, 0};       // body acceleration
  double U[3] = {0, 0, 0};       // I^A S
  Sym3 I;                        // articulated or composite inertia
};

inline Vec3 cross_motion(const Vec3& m1, const Vec3& m2) {
  const Vec2 v = m1[0] * perp(m2.tail<2>()) - m2[0] * perp(m1.tail<2>());
  return Vec3(0.0, v.x(), v.y());
}

inline Vec3 cross_force(const Vec3& m, const Vec3& f) {
  const Vec2 t = m[0] * perp(f.tail<2>());
  return Vec3(cross(m.tail<2>(), f.tail<2>()), t.x(), t.y());
}

inline Mat3 inertia_matrix(double mass, const Vec2& com, double inertia_com) {
  const Vec2 pc = perp(com);
  Mat3 I;
  I << inertia_com + mass * com.squaredNorm(), mass * pc.x(), mass * pc.y(),  //
      mass * pc.x(), mass, 0.0,                                                //
      mass * pc.y(), 0.0, mass;
  return I;
}

}  // namespace whip::planar
