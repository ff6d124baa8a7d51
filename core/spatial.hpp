// Spatial (6-D) algebra in Featherstone's convention, angular part first.
// Motion m = [w; v] (v at the frame origin), force f = [n; f] (n about the origin).
#pragma once
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace whip {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Motion = Vec6;
using Force = Vec6;

inline Mat3 skew(const Vec3& r) {
  Mat3 s;
  s << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return s;
}

// Rotation matrix for a rotation by `angle` about the unit `axis` (Rodrigues).
inline Mat3 axis_rotation(const Vec3& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Mat3 r;
  r << t * x * x + c, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, t * y * y + c, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return r;
}

// Plücker transform from frame A to frame B: E rotates A coordinates into B
// coordinates and r is B's origin in A coordinates. Never formed as 6x6.
// R A R^T for R the rotation by (c, s) = (cos, sin) about coordinate axis k:
// two row and two column updates instead of two 3x3 products.
inline Mat3 rotate_about_coordinate_axis(const Mat3& A, int k, double c, double s) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  Mat3 B = A;
  for (int col = 0; col < 3; ++col) {
    const double ai = A(i, col), aj = A(j, col);
    B(i, col) = c * ai - s * aj;
    B(j, col) = s * ai + c * aj;
  }
  for (int row = 0; row < 3; ++row) {
    const double bi = B(row, i), bj = B(row, j);
    B(row, i) = c * bi - s * bj;
    B(row, j) = s * bi + c * bj;
  }
  return B;
}

struct Transform {
  Mat3 E = Mat3::Identity();
  Vec3 r = Vec3::Zero();
  // Set when E^T is a rotation by (c, s) about coordinate axis `axis_index`:
  // enables the cheap congruence. -1: general rotation.
  int axis_index = -1;
  double c = 1.0, s = 0.0;
  bool translates = true;  // false when r = 0

  Mat3 rotate_out(const Mat3& M) const {  // E^T M E
    if (axis_index >= 0) return rotate_about_coordinate_axis(M, axis_index, c, s);
    return E.transpose() * M * E;
  }

  Motion apply_motion(const Motion& m) const {
    Motion out;
    out.head<3>() = E * m.head<3>();
    out.tail<3>() = E * (m.tail<3>() - r.cross(m.head<3>()));
    return out;
  }
  // B force -> A force (X^T f).
  Force transpose_apply_force(const Force& f) const {
    Force out;
    out.tail<3>() = E.transpose() * f.tail<3>();
    out.head<3>() = E.transpose() * f.head<3>() + r.cross(out.tail<3>());
    return out;
  }
  // B motion -> A motion (X^-1 m).
  Motion inverse_apply_motion(const Motion& m) const {
    Motion out;
    out.head<3>() = E.transpose() * m.head<3>();
    out.tail<3>() = E.transpose() * m.tail<3>() + r.cross(out.head<3>());
    return out;
  }
  // X^T I X for a symmetric 6x6 B-frame inertia: the same inertia in frame A.
  Mat6 transpose_congruence(const Mat6& I) const {
    const Mat3 A = rotate_out(I.topLeftCorner<3, 3>());
    const Mat3 B = rotate_out(I.topRightCorner<3, 3>());
    const Mat3 C = rotate_out(I.bottomRightCorner<3, 3>());
    Mat6 out;
    if (!translates) {
      out << A, B, B.transpose(), C;
      return out;
    }
    const Mat3 rx = skew(r);
    const Mat3 top_right = B + rx * C;
    out.topLeftCorner<3, 3>() = A + rx * B.transpose() - top_right * rx;
    out.topRightCorner<3, 3>() = top_right;
    out.bottomLeftCorner<3, 3>() = top_right.transpose();
    out.bottomRightCorner<3, 3>() = C;
    return out;
  }
};

// Motion cross motion: m1 x m2.
inline Motion cross_motion(const Motion& m1, const Motion& m2) {
  Motion out;
  out.head<3>() = m1.head<3>().cross(m2.head<3>());
  out.tail<3>() = m1.head<3>().cross(m2.tail<3>()) + m1.tail<3>().cross(m2.head<3>());
  return out;
}

// Motion cross force: m x* f.
inline Force cross_force(const Motion& m, const Force& f) {
  Force out;
  out.head<3>() = m.head<3>().cross(f.head<3>()) + m.tail<3>().cross(f.tail<3>());
  out.tail<3>() = m.head<3>().cross(f.tail<3>());
  return out;
}

// Rigid-body inertia: mass, centre of mass c in the body frame, rotational
// inertia Ic about the centre of mass. An ideal point mass has Ic = 0.
struct Inertia {
  double mass = 0.0;
  Vec3 com = Vec3::Zero();
  Mat3 inertia_com = Mat3::Zero();

  Force apply(const Motion& m) const {
    Force h;
    h.tail<3>() = mass * (m.tail<3>() - com.cross(m.head<3>()));
    h.head<3>() = inertia_com * m.head<3>() + com.cross(h.tail<3>());
    return h;
  }
  Mat6 matrix() const {
    const Mat3 cx = skew(com);
    Mat6 out;
    out.topLeftCorner<3, 3>() = inertia_com + mass * cx * cx.transpose();
    out.topRightCorner<3, 3>() = mass * cx;
    out.bottomLeftCorner<3, 3>() = mass * cx.transpose();
    out.bottomRightCorner<3, 3>() = mass * Mat3::Identity();
    return out;
  }
};

}  // namespace whip
