// Joint traits: everything an algorithm needs to know about one joint kind,
// supplied at compile time. The passes (dynamics/aba.cpp, rnea.cpp, crba.cpp,
// momentum.cpp, kinematics.cpp) are written once against this interface; a
// traits object is built per joint by a visitor (dynamics/representation.hpp)
// that switches over the closed set of kinds, so no call is virtual.
//
// Interface of a traits type J over a representation of dimension d (6 for
// spatial motion/force [w; v], 3 for planar [w; vx; vz]), with
// X the parent -> body Plücker transform and S the motion subspace (d x nv):
//   nq, nv                         sizes in q and qd (1 and 1 for every hinge)
//   calc(q)                        the joint's rotation for its nq numbers at q (jcalc, RBDA sec. 4.4)
//   regular()                      false in a singular configuration (a direction node at theta = pi)
//   spring(q, k)                   the spring's generalised force (-k q for a hinge)
//   motion_in(m, out)              out = X m
//   force_out(f, parent)           parent += X^T f
//   inertia_out(I, P)              P += X^T I X                (RBDA eq. 2.66)
//   add_S(x, m)                    m += S x
//   St(f)                          S^T f
//   cross_S(v, x, out)             out = v x (S x)             (c_J = 0 for these joints, RBDA eq. 7.4)
//   inertia_S(I, U)                U = I S
//   transform(X)                   fills a whip::Transform (kinematics, energy, Jacobians)
// The passes index q by Joint::iq and qd by the body. The 2-DOF direction node
// is two bodies of one DOF each (dynamics/direction_traits.hpp), as the hinge2
// node is; its S depends on q, so its bias includes c_J = dS/dt qd.
// Adding a joint type touches (docs/architecture.md, "A joint type"):
//   core/model.hpp             its JointKind value(s), one per body of the joint
//   core/model.cpp             derive_constants(): its nq, iq and slot
//   core/joint_configuration.hpp  its configuration rules and a case in visit_joint_rules
//   dynamics/<kind>_traits.hpp its pass traits (this interface) and a case in dynamics/joint_visitor.hpp
//   core/data.hpp              a scratch member, if its passes need one
//   tests/test_joint_configuration.cpp, tests/test_passes_vs_baseline.cpp
// Nothing above dynamics/ branches on a kind.
#pragma once
#include <cmath>

#include <Eigen/Core>

#include "core/axis_aligned.hpp"
#include "core/model.hpp"
#include "core/planar.hpp"
#include "core/spatial.hpp"

// The traits and representation calls are small and called once per joint per
// pass from inside a switch: force them inline so each case compiles to one
// straight kernel (GCC otherwise outlines the larger ones). The general hinge's
// 3x3 products stay ordinary calls: inlined 13 times over they only bloat the passes.
#if defined(__GNUC__) || defined(__clang__)
#define WHIP_INLINE inline __attribute__((always_inline))
#define WHIP_LAMBDA_INLINE __attribute__((always_inline))
#else
#define WHIP_INLINE inline
#define WHIP_LAMBDA_INLINE
#endif

namespace whip::joints {

using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// cos q and sin q in one call: glibc's sincos runs the code of its sin and cos
// (bit for bit the same values, checked in tests/test_stages.cpp). Not fewer
// instructions, but one call instead of two in the passes: 7-10 % off the
// controlled step (docs/performance.md). The hinges' calc, hence every pass, uses it.
WHIP_INLINE void cos_sin(double q, double& c, double& s) {
#if defined(__GLIBC__)
  ::sincos(q, &s, &c);
#else
  c = std::cos(q);
  s = std::sin(q);
#endif
}

inline Eigen::Map<Vec3> map3(double* p) { return Eigen::Map<Vec3>(p); }
inline Eigen::Map<const Vec3> map3(const double* p) { return Eigen::Map<const Vec3>(p); }
inline Eigen::Map<RowMat3> map33(double* p) { return Eigen::Map<RowMat3>(p); }
inline Eigen::Map<const RowMat3> map33(const double* p) { return Eigen::Map<const RowMat3>(p); }

inline Mat3 unpack_sym(const double* S) {
  Mat3 o;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) o(r, c) = S[sym_index(r, c)];
  return o;
}
inline void add_sym(const Mat3& m, double* S) {
  for (int r = 0; r < 3; ++r)
    for (int c = r; c < 3; ++c) S[sym_index(r, c)] += m(r, c);
}

// Hinge about sign e_K with its origin at the parent's origin (T = -1) or at
// offset e_T. Every transform is one coordinate rotation and one axis shift;
// E^T is the rotation by (c, s) = (cos q, sign sin q) about e_K.
// The traits objects copy what they read into values (c, s, sign, offset):
// the passes store doubles into the body scratch, which would otherwise force
// a reload of every referenced double after each store.
template <int K, int T>
struct AxisHinge {
  static constexpr int nq = 1, nv = 1;
  static constexpr int i = (K + 1) % 3, j = (K + 2) % 3;
  const Joint& joint;
  double& c_out;  // the body's rotation scratch, written by calc
  double& s_out;
  double c = c_out, s = s_out;
  double sign = joint.sign, offset = joint.offset;

  WHIP_INLINE void calc(const double* q) {
    cos_sin(q[0], c, s);
    s *= sign;
    c_out = c;
    s_out = s;
  }
  WHIP_INLINE bool regular() const { return true; }
  WHIP_INLINE double spring(const double* q, double k) const { return -k * q[0]; }
  // v -> E v and v -> E^T v.
  WHIP_INLINE void rotate_in(const double* v, double* out) const {
    out[K] = v[K];
    out[i] = c * v[i] + s * v[j];
    out[j] = -s * v[i] + c * v[j];
  }
  WHIP_INLINE void rotate_out(const double* v, double* out) const {
    out[K] = v[K];
    out[i] = c * v[i] - s * v[j];
    out[j] = s * v[i] + c * v[j];
  }
  WHIP_INLINE void motion_in(const double* m, double* out) const {  // [E w; E (v - r x w)]
    double lin[3] = {m[3], m[4], m[5]};
    if constexpr (T >= 0) {
      constexpr int P = (T + 1) % 3, Q = (T + 2) % 3;  // -r x w with r = d e_T: (P: d w_Q, Q: -d w_P)
      lin[P] += offset * m[Q];
      lin[Q] -= offset * m[P];
    }
    rotate_in(m, out);
    rotate_in(lin, out + 3);
  }
  WHIP_INLINE void force_out(const double* f, double* parent) const {  // [E^T n + r x E^T f; E^T f]
    double n[3], l[3];
    rotate_out(f, n);
    rotate_out(f + 3, l);
    if constexpr (T >= 0) {
      constexpr int P = (T + 1) % 3, Q = (T + 2) % 3;
      n[P] -= offset * l[Q];
      n[Q] += offset * l[P];
    }
    for (int r = 0; r < 3; ++r) {
      parent[r] += n[r];
      parent[3 + r] += l[r];
    }
  }
  // R S R^T for symmetric S, R = E^T.
  WHIP_INLINE void rotate_sym(const double* S, double o[3][3]) const {
    const double a = S[sym_index(i, i)], b = S[sym_index(i, j)], d = S[sym_index(j, j)];
    const double ki = S[sym_index(K, i)], kj = S[sym_index(K, j)];
    const double cc = c * c, ss = s * s, cs = c * s;
    o[K][K] = S[sym_index(K, K)];
    o[K][i] = o[i][K] = c * ki - s * kj;
    o[K][j] = o[j][K] = s * ki + c * kj;
    o[i][i] = cc * a - 2.0 * cs * b + ss * d;
    o[j][j] = ss * a + 2.0 * cs * b + cc * d;
    o[i][j] = o[j][i] = cs * (a - d) + (cc - ss) * b;
  }
  // R B R^T for a general (row-major) B.
  WHIP_INLINE void rotate_general(const double* B, double o[3][3]) const {
    double rows[3][3];
    for (int col = 0; col < 3; ++col) {
      rows[K][col] = B[3 * K + col];
      rows[i][col] = c * B[3 * i + col] - s * B[3 * j + col];
      rows[j][col] = s * B[3 * i + col] + c * B[3 * j + col];
    }
    for (int r = 0; r < 3; ++r) {
      o[r][K] = rows[r][K];
      o[r][i] = c * rows[r][i] - s * rows[r][j];
      o[r][j] = s * rows[r][i] + c * rows[r][j];
    }
  }
  // P += X^T I X: rotate the blocks, then shift by r = d e_T:
  // [A + rx B^T - W rx, W; W^T, C] with W = B + rx C.
  WHIP_INLINE void inertia_out(const SymInertia6& I, SymInertia6& P) const {
    double Ar[3][3], Br[3][3], Cr[3][3];
    rotate_sym(I.A, Ar);
    rotate_general(I.B, Br);
    rotate_sym(I.C, Cr);
    for (int r = 0; r < 3; ++r)
      for (int cc = r; cc < 3; ++cc) P.C[sym_index(r, cc)] += Cr[r][cc];
    if constexpr (T < 0) {
      for (int r = 0; r < 3; ++r) {
        for (int cc = r; cc < 3; ++cc) P.A[sym_index(r, cc)] += Ar[r][cc];
        for (int cc = 0; cc < 3; ++cc) P.B[3 * r + cc] += Br[r][cc];
      }
    } else {
      constexpr int Pi = (T + 1) % 3, Qi = (T + 2) % 3;  // rx rows: P = -d row Q, Q = d row P
      const double d = offset;
      double W[3][3];
      for (int r = 0; r < 3; ++r)
        for (int cc = 0; cc < 3; ++cc) W[r][cc] = Br[r][cc];
      for (int cc = 0; cc < 3; ++cc) {
        W[Pi][cc] -= d * Cr[Qi][cc];
        W[Qi][cc] += d * Cr[Pi][cc];
      }
      auto rx_bt = [&](int r, int cc) { return r == Pi ? -d * Br[cc][Qi] : (r == Qi ? d * Br[cc][Pi] : 0.0); };
      auto w_rx = [&](int r, int cc) { return cc == Pi ? d * W[r][Qi] : (cc == Qi ? -d * W[r][Pi] : 0.0); };
      for (int r = 0; r < 3; ++r) {
        for (int cc = r; cc < 3; ++cc) P.A[sym_index(r, cc)] += Ar[r][cc] + rx_bt(r, cc) - w_rx(r, cc);
        for (int cc = 0; cc < 3; ++cc) P.B[3 * r + cc] += W[r][cc];
      }
    }
  }
  WHIP_INLINE void add_S(double x, double* m) const { m[K] += sign * x; }
  WHIP_INLINE double St(const double* f) const { return sign * f[K]; }
  WHIP_INLINE void cross_S(const double* v, double x, double* out) const {  // v x [sign x e_K; 0]
    const double w = sign * x;
    out[K] = 0.0;
    out[i] = w * v[j];
    out[j] = -w * v[i];
    out[3 + K] = 0.0;
    out[3 + i] = w * v[3 + j];
    out[3 + j] = -w * v[3 + i];
  }
  WHIP_INLINE void inertia_S(const SymInertia6& I, double* U) const {  // sign [A e_K; B^T e_K]
    for (int r = 0; r < 3; ++r) {
      U[r] = sign * I.A[sym_index(r, K)];
      U[3 + r] = sign * I.B[3 * K + r];
    }
  }
  WHIP_INLINE void transform(Transform& X) const {
    X.axis_index = K;
    X.c = c;
    X.s = s;
    X.E.setIdentity();  // E = R^T, R the rotation about +e_K by (c, s)
    X.E(i, i) = c;
    X.E(j, j) = c;
    X.E(i, j) = s;
    X.E(j, i) = -s;
    X.r = joint.origin;
    X.translates = T >= 0;
    X.translation_axis = T;
  }
};

// A joint transform in full: rotation E (parent -> body) and the joint origin r
// (RBDA eq. 2.24, X = [E 0; -E rx E]), for joints whose E is no coordinate rotation.
struct FullTransform {
  const Joint& joint;
  Mat3& E;

  void motion_in(const double* m, double* out) const {
    const auto w = map3(m);
    const auto v = map3(m + 3);
    map3(out) = E * w;
    map3(out + 3) = E * (v - joint.origin.cross(w));
  }
  void force_out(const double* f, double* parent) const {
    const Vec3 l = E.transpose() * map3(f + 3);
    map3(parent) += E.transpose() * map3(f) + joint.origin.cross(l);
    map3(parent + 3) += l;
  }
  void inertia_out(const SymInertia6& I, SymInertia6& P) const {
    const Mat3 A = E.transpose() * unpack_sym(I.A) * E;
    const Mat3 B = E.transpose() * map33(I.B) * E;
    const Mat3 C = E.transpose() * unpack_sym(I.C) * E;
    const Mat3 rx = skew(joint.origin);
    const Mat3 W = B + rx * C;
    add_sym(A + rx * B.transpose() - W * rx, P.A);
    map33(P.B) += W;
    add_sym(C, P.C);
  }
  // U = I [s; 0] for an angular motion axis s.
  static void inertia_axis(const SymInertia6& I, const Vec3& s, double* U) {
    map3(U) = unpack_sym(I.A) * s;
    map3(U + 3) = map33(I.B).transpose() * s;
  }
  WHIP_INLINE void transform(Transform& X) const {
    X.axis_index = -1;
    if (&X.E != &E) X.E = E;
    X.r = joint.origin;
    X.translates = !joint.origin.isZero();
    X.translation_axis = joint.origin_axis;
  }
};

// The identity transform of a direction node's second body and a ball joint's second and third.
struct IdentityTransform {
  WHIP_INLINE void motion_in(const double* m, double* out) const {
    for (int r = 0; r < 6; ++r) out[r] = m[r];
  }
  WHIP_INLINE void force_out(const double* f, double* parent) const {
    for (int r = 0; r < 6; ++r) parent[r] += f[r];
  }
  WHIP_INLINE void inertia_out(const SymInertia6& I, SymInertia6& P) const {
    for (int r = 0; r < 6; ++r) {
      P.A[r] += I.A[r];
      P.C[r] += I.C[r];
    }
    for (int r = 0; r < 9; ++r) P.B[r] += I.B[r];
  }
  WHIP_INLINE void transform(Transform& X) const {
    X.axis_index = 0;  // E = I: the rotation by (1, 0) about x
    X.c = 1.0;
    X.s = 0.0;
    X.E.setIdentity();
    X.r.setZero();
    X.translates = false;
    X.translation_axis = -1;
  }
};

// Hinge about any unit axis a, origin anywhere: E = R(a, q)^T in full.
struct GeneralHinge : FullTransform {
  static constexpr int nq = 1, nv = 1;

  void calc(const double* q) { E.noalias() = axis_rotation(joint.axis, q[0]).transpose(); }
  WHIP_INLINE bool regular() const { return true; }
  WHIP_INLINE double spring(const double* q, double k) const { return -k * q[0]; }
  WHIP_INLINE void add_S(double x, double* m) const { map3(m) += joint.axis * x; }
  WHIP_INLINE double St(const double* f) const { return joint.axis.dot(map3(f)); }
  WHIP_INLINE void cross_S(const double* v, double x, double* out) const {
    const Vec3 w = joint.axis * x;
    map3(out) = map3(v).cross(w);
    map3(out + 3) = map3(v + 3).cross(w);
  }
  void inertia_S(const SymInertia6& I, double* U) const { inertia_axis(I, joint.axis, U); }
};

// Hinge about -y of a planar model, in the planar representation [w; vx; vz]
// (core/planar.hpp): the transform is a 2-D rotation by q and a shift by the
// in-plane origin r = (rx, rz).
struct PlanarHinge {
  static constexpr int nq = 1, nv = 1;
  const Joint& joint;
  double& c_out;  // the body's rotation scratch, written by calc
  double& s_out;
  double c = c_out, s = s_out;
  double rx = joint.origin.x(), rz = joint.origin.z();

  WHIP_INLINE void calc(const double* q) {
    cos_sin(q[0], c, s);
    c_out = c;
    s_out = s;
  }
  WHIP_INLINE bool regular() const { return true; }
  WHIP_INLINE double spring(const double* q, double k) const { return -k * q[0]; }
  WHIP_INLINE void motion_in(const double* m, double* out) const {  // [w; E (v + w x r)]
    const double tx = m[1] - m[0] * rz, tz = m[2] + m[0] * rx;
    out[0] = m[0];
    out[1] = c * tx + s * tz;
    out[2] = -s * tx + c * tz;
  }
  WHIP_INLINE void force_out(const double* f, double* parent) const {  // [n + r x E^T f; E^T f]
    const double fx = c * f[1] - s * f[2], fz = s * f[1] + c * f[2];
    parent[0] += f[0] + rx * fz - rz * fx;
    parent[1] += fx;
    parent[2] += fz;
  }
  // P += X^T I X (planar::Transform::transpose_congruence written out).
  WHIP_INLINE void inertia_out(const planar::Sym3& I, planar::Sym3& P) const {
    const double ax = -c * rz + s * rx, az = s * rz + c * rx;  // E perp(r)
    const double e0 = I.a01 + I.a11 * ax + I.a12 * az, e1 = I.a02 + I.a12 * ax + I.a22 * az;
    const double cc = c * c, ss = s * s, cs = c * s;
    P.a00 += I.a00 + ax * (I.a01 + e0) + az * (I.a02 + e1);
    P.a01 += c * e0 - s * e1;
    P.a02 += s * e0 + c * e1;
    P.a11 += cc * I.a11 - 2.0 * cs * I.a12 + ss * I.a22;
    P.a22 += ss * I.a11 + 2.0 * cs * I.a12 + cc * I.a22;
    P.a12 += cs * (I.a11 - I.a22) + (cc - ss) * I.a12;
  }
  WHIP_INLINE void add_S(double x, double* m) const { m[0] += x; }
  WHIP_INLINE double St(const double* f) const { return f[0]; }
  WHIP_INLINE void cross_S(const double* v, double x, double* out) const {  // v x [x; 0; 0]
    out[0] = 0.0;
    out[1] = x * v[2];
    out[2] = -x * v[1];
  }
  WHIP_INLINE void inertia_S(const planar::Sym3& I, double* U) const {
    U[0] = I.a00;
    U[1] = I.a01;
    U[2] = I.a02;
  }
};

}  // namespace whip::joints
