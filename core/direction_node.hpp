// The direction node's geometry (issue 15): a spatial whip node whose
// configuration is a unit quaternion Q = (w, x, y, z) (nq = 4, MuJoCo's order),
// the node body's orientation R(Q) in its parent's frame, and whose velocity is
// the angular velocity relative to the parent perpendicular to the link (nv = 2):
// in body coordinates
//
//   w_b = (u1, -u2, 0),  Q' = 1/2 Q (x) (0, w_b),
//
// about the body's x and -y axes (the hinge2 node's axes at rest). The link
// points along the body's -z, so its direction in the parent frame is
// d = R(Q) a with a = -e_z. The motion subspace is constant in body
// coordinates, so the joint's apparent derivative c_J is zero (RBDA sec. 3.5).
//
// The twist. Q also holds a turn about the link, which has no rate of its own:
// it follows from the path (w_b has no z part, but the turns about x and y do
// not commute), so it drifts and is not a function of d. It is harmless: the
// node's mass is a point on the link axis (or a sphere, whose inertia is the
// same about every axis), and the child's state is its rotation relative to
// this body, so positions, velocities, energies and forces depend on d and its
// rate only. Every d has a regular Q, so the coordinates have no singularity.
//
// Spring (log map): torque -k theta n on the link, theta = angle(a, d),
// n = a x d / |a x d| = (d_y, -d_x, 0) / sin(theta) in the parent frame; its
// generalised forces are the body-frame torque t_b = R^T (-k theta n) on the
// rates: Q1 = t_b.x, Q2 = -t_b.y. That is the gradient of the energy
// 1/2 k theta^2, and for small angles the hinge2 node's spring -k q. At
// theta = pi the axis n is undefined: a sprung node (k != 0) there is in its
// only singular state; an unsprung one (the free handle) has none.
#pragma once
#include <cmath>

#include <Eigen/Core>

#include "core/spatial.hpp"

namespace whip {

using Vec4 = Eigen::Matrix<double, 4, 1>;

// One direction node's geometry at its Q, shared by its two bodies (Data).
struct DirectionScratch {
  Mat3 E = Mat3::Identity();  // R(Q)^T: parent -> body coordinates
  Vec3 d = Vec3(0.0, 0.0, -1.0);
  double one_plus_cos = 2.0;    // 1 + cos(theta) = 1 - d_z
  // The angle terms, computed on first use after direction_calc (only the
  // springs need them: the kinematics passes skip the atan2).
  bool angle_ready = true;
  double theta = 0.0;           // the angle between d and the parent's link
  double theta_over_sin = 1.0;  // theta / sin(theta), 1 at theta = 0
  double u1 = 0.0;              // the first rate, recorded by the first body in a velocity pass
};

// theta / sin(theta) from sin and cos (series below 1e-4 near theta = 0: error < 1e-17).
inline double direction_angle_over_sin(double s, double c) {
  return s > 1e-4 || c < 0.0 ? std::atan2(s, c) / s : 1.0 + s * s / 6.0;
}

// The link direction d = R(Q) (0, 0, -1) for Q = q / |q| (any length > 0).
inline Vec3 link_direction(const double* q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double n2 = w * w + x * x + y * y + z * z;
  return Vec3(-2.0 * (x * z + w * y), -2.0 * (y * z - w * x), 2.0 * (x * x + y * y) - n2) / n2;
}

// The angle theta between d and a = -e_z.
inline double direction_angle(const double* q) {
  const Vec3 d = link_direction(q);
  return std::atan2(std::sqrt(d.x() * d.x() + d.y() * d.y()), -d.z());
}

// Fills the scratch for Q = q / |q| (q may be off the unit sphere inside an RK4 stage).
inline void direction_calc(const double* q, DirectionScratch& ds) {
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  // E = R^T, R the rotation matrix of (w, x, y, z).
  ds.E << 1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y + w * z), 2.0 * (x * z - w * y),  //
      2.0 * (x * y - w * z), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z + w * x),      //
      2.0 * (x * z + w * y), 2.0 * (y * z - w * x), 1.0 - 2.0 * (x * x + y * y);
  ds.d = -ds.E.row(2).transpose();
  ds.one_plus_cos = 1.0 - ds.d.z();
  ds.angle_ready = false;
}

// theta and theta / sin(theta) into the scratch, once per direction_calc.
inline void direction_angle_terms(DirectionScratch& ds) {
  if (ds.angle_ready) return;
  const double c = -ds.d.z(), s = std::sqrt(ds.d.x() * ds.d.x() + ds.d.y() * ds.d.y());
  ds.theta = std::atan2(s, c);
  ds.theta_over_sin = direction_angle_over_sin(s, c);
  ds.angle_ready = true;
}

// The spring's generalised force on rate `rate` (0: u1 about x, 1: u2 about -y).
inline double direction_spring(DirectionScratch& ds, double k, int rate) {
  if (k == 0.0) return 0.0;  // exact at theta = pi too, where theta / sin(theta) is infinite
  direction_angle_terms(ds);
  const double f = -k * ds.theta_over_sin;  // t = f (d_y, -d_x, 0), t_b = E t
  const double tb = f * (ds.E(rate, 0) * ds.d.y() - ds.E(rate, 1) * ds.d.x());
  return rate == 0 ? tb : -tb;
}

// The Hamilton product a (x) b of (w, x, y, z) quaternions.
inline Vec4 quaternion_product(const Vec4& a, const Vec4& b) {
  return Vec4(a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],  //
              a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],  //
              a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],  //
              a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]);
}

// Q' = 1/2 Q (x) (0, u1, -u2, 0).
inline Vec4 direction_rate(const double* q, double u1, double u2) {
  return 0.5 * quaternion_product(Vec4(q[0], q[1], q[2], q[3]), Vec4(0.0, u1, -u2, 0.0));
}

// Q <- Q (x) exp(h w_b / 2): the exact turn at the constant body rate w_b = (u1, -u2, 0), renormalised.
inline Vec4 direction_step(const double* q, double u1, double u2, double h) {
  const Vec4 Q(q[0], q[1], q[2], q[3]);
  const double w = std::hypot(u1, u2);
  if (w == 0.0) return Q / Q.norm();
  const double half = 0.5 * h * w, s = std::sin(half) / w;
  const Vec4 out = quaternion_product(Q, Vec4(std::cos(half), s * u1, -s * u2, 0.0));
  return out / out.norm();
}

// The quaternion of the smallest rotation taking a = -e_z to the unit d (no
// twist about the link); at d = -a (theta = pi), the half turn about x.
inline Vec4 direction_quaternion(const Vec3& d) {
  const Vec3 v(d.y(), -d.x(), 0.0);  // a x d
  const double c1 = 1.0 - d.z();     // 1 + a . d
  if (c1 < 1e-12) return Vec4(0.0, 1.0, 0.0, 0.0);
  const Vec4 q(c1, v.x(), v.y(), 0.0);
  return q / q.norm();
}

}  // namespace whip
