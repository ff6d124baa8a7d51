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

// R A R^T for R the rotation by (c, s) = (cos, sin) about coordinate axis K:
// two row and two column updates instead of two 3x3 products.
template <int K>
inline Mat3 rotate_about_axis(const Mat3& A, double c, double s) {
  constexpr int i = (K + 1) % 3, j = (K + 2) % 3;
  Mat3 B;
  B.row(K) = A.row(K);
  B.row(i) = c * A.row(i) - s * A.row(j);
  B.row(j) = s * A.row(i) + c * A.row(j);
  const Eigen::Vector3d bi = B.col(i);
  B.col(i) = c * bi - s * B.col(j);
  B.col(j) = s * bi + c * B.col(j);
  return B;
}

inline Mat3 rotate_about_coordinate_axis(const Mat3& A, int k, double c, double s) {
  switch (k) {
    case 0: return rotate_about_axis<0>(A, c, s);
    case 1: return rotate_about_axis<1>(A, c, s);
    default: return rotate_about_axis<2>(A, c, s);
  }
}

// d [e_K]x M and M d [e_K]x, with e_K x v = (.., -v_j at i, v_i at j).
template <int K>
inline Mat3 axis_skew_times(double d, const Mat3& M) {
  constexpr int i = (K + 1) % 3, j = (K + 2) % 3;
  Mat3 out;
  out.row(K).setZero();
  out.row(i) = -d * M.row(j);
  out.row(j) = d * M.row(i);
  return out;
}
template <int K>
inline Mat3 times_axis_skew(double d, const Mat3& M) {
  constexpr int i = (K + 1) % 3, j = (K + 2) % 3;
  Mat3 out;
  out.col(K).setZero();
  out.col(i) = d * M.col(j);
  out.col(j) = -d * M.col(i);
  return out;
}

// Plücker transform from frame A to frame B: E rotates A coordinates into B
// coordinates and r is B's origin in A coordinates. Never formed as 6x6.
struct Transform {
  Mat3 E = Mat3::Identity();
  Vec3 r = Vec3::Zero();
  // Set when E^T is a rotation by (c, s) about coordinate axis `axis_index`:
  // enables the cheap congruence. -1: general rotation.
  int axis_index = -1;
  double c = 1.0, s = 0.0;
  bool translates = true;  // false when r = 0
  int translation_axis = -1;  // k when r = d e_k, else -1

  Mat3 rotate_out_matrix(const Mat3& M) const {  // E^T M E
    if (axis_index >= 0) return rotate_about_coordinate_axis(M, axis_index, c, s);
    return E.transpose() * M * E;
  }

  Vec3 rotate_in(const Vec3& v) const {  // E v
    if (axis_index < 0) return E * v;
    const int i = (axis_index + 1) % 3, j = (axis_index + 2) % 3;
    Vec3 out = v;
    out[i] = c * v[i] + s * v[j];
    out[j] = -s * v[i] + c * v[j];
    return out;
  }
  Vec3 rotate_out(const Vec3& v) const {  // E^T v
    if (axis_index < 0) return E.transpose() * v;
    const int i = (axis_index + 1) % 3, j = (axis_index + 2) % 3;
    Vec3 out = v;
    out[i] = c * v[i] - s * v[j];
    out[j] = s * v[i] + c * v[j];
    return out;
  }

  Motion apply_motion(const Motion& m) const {
    Motion out;
    out.head<3>() = rotate_in(m.head<3>());
    out.tail<3>() = translates ? rotate_in(m.tail<3>() - r.cross(m.head<3>())) : rotate_in(m.tail<3>());
    return out;
  }
  // B force -> A force (X^T f).
  Force transpose_apply_force(const Force& f) const {
    Force out;
    out.tail<3>() = rotate_out(f.tail<3>());
    out.head<3>() = rotate_out(f.head<3>());
    if (translates) out.head<3>() += r.cross(out.tail<3>());
    return out;
  }
  // parent += X^T I X for a symmetric 6x6 B-frame inertia I: the same inertia
  // in frame A. With r = x r, [A B; B^T C] rotated to A' B' C':
  //   [A' + rx B'^T - (B' + rx C') rx, B' + rx C'; (B' + rx C')^T, C'].
  void add_transpose_congruence(const Mat6& I, Mat6& parent) const {
    const Mat3 A = rotate_out_matrix(I.topLeftCorner<3, 3>());
    const Mat3 B = rotate_out_matrix(I.topRightCorner<3, 3>());
    const Mat3 C = rotate_out_matrix(I.bottomRightCorner<3, 3>());
    parent.bottomRightCorner<3, 3>() += C;
    if (!translates) {
      parent.topLeftCorner<3, 3>() += A;
      parent.topRightCorner<3, 3>() += B;
      parent.bottomLeftCorner<3, 3>() += B.transpose();
      return;
    }
    const Mat3 top_right = B + skew_times(C);
    parent.topLeftCorner<3, 3>() += A + skew_times(B.transpose()) - times_skew(top_right);
    parent.topRightCorner<3, 3>() += top_right;
    parent.bottomLeftCorner<3, 3>() += top_right.transpose();
  }
  Mat6 transpose_congruence(const Mat6& I) const {
    Mat6 out = Mat6::Zero();
    add_transpose_congruence(I, out);
    return out;
  }

  // rx M and M rx; cheap when r lies on a coordinate axis (translation_axis >= 0).
  Mat3 skew_times(const Mat3& M) const {
    switch (translation_axis) {
      case 0: return axis_skew_times<0>(r[0], M);
      case 1: return axis_skew_times<1>(r[1], M);
      case 2: return axis_skew_times<2>(r[2], M);
      default: return skew(r) * M;
    }
  }
  Mat3 times_skew(const Mat3& M) const {
    switch (translation_axis) {
      case 0: return times_axis_skew<0>(r[0], M);
      case 1: return times_axis_skew<1>(r[1], M);
      case 2: return times_axis_skew<2>(r[2], M);
      default: return M * skew(r);
    }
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
