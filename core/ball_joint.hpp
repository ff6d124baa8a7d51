// The ball joint (issue 37): a spherical joint whose configuration is a unit
// quaternion Q = (w, x, y, z) (nq = 4, MuJoCo's order), the body's rotation
// R(Q) in its parent's frame, and whose velocity is the body's angular velocity
// relative to the parent in body coordinates (nv = 3, MuJoCo's ball-joint qvel):
//
//   w_b = (u1, u2, u3),  Q' = 1/2 Q (x) (0, w_b).
//
// As the direction node (core/direction_node.hpp) it is carried by bodies of
// one rate each, here three: the first carries R(Q) and the rate about body x,
// the second and third have identity transforms and the rates about body y
// and z; the third carries the joint's body. The motion subspace is constant
// in body coordinates, so c_J = 0, and the joint's bias v x (S u) is added
// once, at the third body (dynamics/ball_traits.hpp). Every rotation has a
// regular Q: the coordinates have no singular state.
//
// Also here: the SO(3) maps the ball shoulder's controller uses (log, exp).
#pragma once
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "core/direction_node.hpp"
#include "core/spatial.hpp"

namespace whip {

// One ball joint's geometry at its Q, shared by its three bodies (Data).
struct BallScratch {
  Mat3 E = Mat3::Identity();  // R(Q)^T: parent -> body coordinates
  double u1 = 0.0, u2 = 0.0;  // the first two rates, recorded in a velocity pass for the third body's bias
};

// R(Q) for Q = q / |q| (any length > 0).
inline Mat3 quaternion_rotation(const double* q) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  Mat3 R;
  R << 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - w * z), 2.0 * (x * z + w * y),  //
      2.0 * (x * y + w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - w * x),      //
      2.0 * (x * z - w * y), 2.0 * (y * z + w * x), 1.0 - 2.0 * (x * x + y * y);
  return R;
}

inline void ball_calc(const double* q, BallScratch& bs) { bs.E = quaternion_rotation(q).transpose(); }

// The unit quaternion of rotation R (Shepperd's method), w >= 0.
inline Vec4 rotation_quaternion(const Mat3& R) {
  const double t = R.trace();
  Vec4 q;
  if (t >= R(0, 0) && t >= R(1, 1) && t >= R(2, 2)) {
    const double r = std::sqrt(1.0 + t);
    q << 0.5 * r, (R(2, 1) - R(1, 2)) / (2.0 * r), (R(0, 2) - R(2, 0)) / (2.0 * r), (R(1, 0) - R(0, 1)) / (2.0 * r);
  } else {
    int k = 0;
    if (R(1, 1) > R(k, k)) k = 1;
    if (R(2, 2) > R(k, k)) k = 2;
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const double r = std::sqrt(1.0 + R(k, k) - R(i, i) - R(j, j));
    q[0] = (R(j, i) - R(i, j)) / (2.0 * r);
    q[1 + k] = 0.5 * r;
    q[1 + i] = (R(i, k) + R(k, i)) / (2.0 * r);
    q[1 + j] = (R(j, k) + R(k, j)) / (2.0 * r);
  }
  if (q[0] < 0.0) q = -q;
  return q / q.norm();
}

// The rotation vector of the unit quaternion q (angle in [0, pi], w >= 0 taken): log(R(q)).
inline Vec3 quaternion_log(Vec4 q) {
  if (q[0] < 0.0) q = -q;
  const Vec3 v(q[1], q[2], q[3]);
  const double s = v.norm();
  if (s < 1e-8) return (2.0 / q[0]) * v;  // 2 atan2(s, w) / s = 2 / w (1 + O(s^2)): error < 1e-16
  return (2.0 * std::atan2(s, q[0]) / s) * v;
}

// log(R) in so(3) as a rotation vector, |log R| <= pi.
inline Vec3 rotation_log(const Mat3& R) { return quaternion_log(rotation_quaternion(R)); }

// exp(w) (Rodrigues).
inline Mat3 rotation_exp(const Vec3& w) {
  const double a = w.norm();
  if (a == 0.0) return Mat3::Identity();
  return axis_rotation(w / a, a);
}

// Q' = 1/2 Q (x) (0, w_b).
inline Vec4 ball_rate(const double* q, const Vec3& w) {
  return 0.5 * quaternion_product(Vec4(q[0], q[1], q[2], q[3]), Vec4(0.0, w.x(), w.y(), w.z()));
}

// Q <- Q (x) exp(h w_b / 2): the exact turn at the constant body rate w_b, renormalised.
inline Vec4 ball_step(const double* q, const Vec3& w, double h) {
  const Vec4 Q(q[0], q[1], q[2], q[3]);
  const double a = w.norm();
  if (a == 0.0) return Q / Q.norm();
  const double half = 0.5 * h * a, s = std::sin(half) / a;
  const Vec4 out = quaternion_product(Q, Vec4(std::cos(half), s * w.x(), s * w.y(), s * w.z()));
  return out / out.norm();
}

}  // namespace whip
