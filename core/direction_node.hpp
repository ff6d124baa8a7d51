// The direction node's geometry (issue 15): a spatial whip node whose
// configuration is the unit link direction d in the parent frame (nq = 3) and
// whose velocity is the relative angular velocity perpendicular to the link
// (nv = 2). With a = -e_z the parent's link (rest) direction:
//
//   R(d) = c I + [v]x + v v^T / (1 + c),  c = a.d = -d_z,  v = a x d = (d_y, -d_x, 0)
//
// is the minimal rotation taking a to d (Rodrigues about a x d), the node
// body's orientation in the parent frame. It is defined except at d = -a
// (theta = pi, 1 + c = 0): the node's only singular state. The rates
// u = (u1, u2) are about the body's x and -y axes (the hinge2 node's axes at
// rest), so the perpendicular angular velocity is w = R (u1, -u2, 0) and
//
//   d' = w x d = R (u2, u1, 0).
//
// The frame R(d) also turns about the link (the minimal rotation's twist),
// tau = (g . w_b) / (1 + c) with g = R^T a = (-d_x, -d_y, d_z), so the body's
// angular velocity relative to the parent, in body coordinates, is S u with
//
//   S = [1 0; 0 -1; beta1 beta2],  beta1 = -d_x / (1 - d_z),  beta2 = d_y / (1 - d_z),
//
// and the apparent derivative (RBDA sec. 3.5, c_J = dS/dt u) is (0, 0, beta' . u).
// For a point mass on the link axis the twist carries no energy; a sphere
// (r > 0) turns with the frame, as the hinge2 node's sphere turns with its hinges.
//
// Spring (log map): torque -k theta n on the link, theta = angle(a, d),
// n = a x d / |a x d|; its generalised forces on u are S^T (-k theta n):
//   Q1 = -k theta d_y / sin(theta),  Q2 = -k theta d_x / sin(theta),
// the gradient of the energy 1/2 k theta^2 (theta' = n . w). For small angles
// d_y ~ q_x and d_x ~ q_y: the hinge2 node's spring -k q.
#pragma once
#include <cmath>

#include <Eigen/Core>

#include "core/spatial.hpp"

namespace whip {

// One direction node's geometry at its d, shared by its two bodies (Data).
struct DirectionScratch {
  Mat3 E = Mat3::Identity();  // R(d)^T: parent -> body coordinates
  Vec3 d = Vec3(0.0, 0.0, -1.0);
  double one_plus_cos = 2.0;  // 1 + c = 1 - d_z
  double beta[2] = {0.0, 0.0};
  double theta = 0.0;           // the angle between d and the parent's link
  double theta_over_sin = 1.0;  // theta / sin(theta), 1 at theta = 0
  double u[2] = {0.0, 0.0};     // the node's rates, recorded by its first body in a velocity pass
};

// theta / sin(theta) from sin and cos (series below 1e-4: error < 1e-17).
inline double direction_angle_over_sin(double s, double c) {
  return s > 1e-4 ? std::atan2(s, c) / s : 1.0 + s * s / 6.0;
}

// The angle theta between d and a = -e_z (d of any length > 0).
inline double direction_angle(const double* q) {
  return std::atan2(std::hypot(q[0], q[1]), -q[2]);
}

// Fills the scratch for d = q / |q| (q may be off the unit sphere inside an RK4 stage).
inline void direction_calc(const double* q, DirectionScratch& ds) {
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  const Vec3 d(q[0] / norm, q[1] / norm, q[2] / norm);
  ds.d = d;
  const double c = -d.z(), c1 = 1.0 - d.z();
  ds.one_plus_cos = c1;
  const double f = 1.0 / c1;
  const double vx = d.y(), vy = -d.x();  // v = a x d
  // E = R^T = c I - [v]x + v v^T / (1 + c).
  ds.E << c + f * vx * vx, f * vx * vy, -vy,  //
      f * vx * vy, c + f * vy * vy, vx,       //
      vy, -vx, c;
  ds.beta[0] = -d.x() * f;
  ds.beta[1] = d.y() * f;
  const double s = std::hypot(d.x(), d.y());
  ds.theta = std::atan2(s, c);
  ds.theta_over_sin = direction_angle_over_sin(s, c);
}

// d' = R (u2, u1, 0) for the scratch's d.
inline Vec3 direction_rate(const DirectionScratch& ds, double u1, double u2) {
  return ds.E.transpose() * Vec3(u2, u1, 0.0);
}

// d <- exp(h [w]x) d: the exact rotation of d at the constant perpendicular
// angular velocity w (w . d = 0): d cos(phi) + (w x d) / |w| sin(phi), phi = h |w|.
inline Vec3 direction_step(const DirectionScratch& ds, double u1, double u2, double h) {
  const double w = std::hypot(u1, u2);
  if (w == 0.0) return ds.d;
  const double phi = h * w;
  const Vec3 out = std::cos(phi) * ds.d + (std::sin(phi) / w) * direction_rate(ds, u1, u2);
  return out / out.norm();
}

}  // namespace whip
