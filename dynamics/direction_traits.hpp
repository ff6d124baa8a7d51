// Joint traits of the direction node (core/direction_node.hpp): two bodies of
// one DOF each at the node's point, as the hinge2 node's two hinges. The first
// (massless) carries the rotation R(d) and the rate u1 about body x; the
// second has the identity transform and the rate u2 about body -y. Both motion
// axes s_k = S e_k depend on d through beta (the minimal rotation's twist), so
// the node's bias acceleration is v x (S u) + c_J with c_J = (0, 0, beta' . u)
// (RBDA sec. 3.5, eq. 3.42): it needs both rates and is added once, at the
// second body, which sees both (the first records u1 in the node scratch in
// the same outward pass; its own bias is zero).
#pragma once
#include "core/direction_node.hpp"
#include "dynamics/joint_traits.hpp"

namespace whip::joints {

struct DirectionFirst : FullTransform {
  static constexpr int nq = 3, nv = 1;
  DirectionScratch& ds;

  void calc(const double* q) { direction_calc(q, ds); }  // E = R(d)^T lives in ds
  WHIP_INLINE bool regular() const { return ds.one_plus_cos > Model::singular_direction; }
  WHIP_INLINE double spring(const double*, double k) const { return -k * ds.theta_over_sin * ds.d.y(); }
  WHIP_INLINE Vec3 axis() const { return Vec3(1.0, 0.0, ds.beta[0]); }
  WHIP_INLINE void add_S(double x, double* m) const {
    m[0] += x;
    m[2] += ds.beta[0] * x;
  }
  WHIP_INLINE double St(const double* f) const { return f[0] + ds.beta[0] * f[2]; }
  WHIP_INLINE void cross_S(const double*, double x, double* out) const {
    ds.u[0] = x;
    for (int r = 0; r < 6; ++r) out[r] = 0.0;
  }
  void inertia_S(const SymInertia6& I, double* U) const { inertia_axis(I, axis(), U); }
};

struct DirectionSecond {
  static constexpr int nq = 0, nv = 1;
  DirectionScratch& ds;

  WHIP_INLINE void calc(const double*) const {}  // the first body computed the node's geometry
  WHIP_INLINE bool regular() const { return true; }
  WHIP_INLINE double spring(const double*, double k) const { return -k * ds.theta_over_sin * ds.d.x(); }
  WHIP_INLINE Vec3 axis() const { return Vec3(0.0, -1.0, ds.beta[1]); }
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
  WHIP_INLINE void add_S(double x, double* m) const {
    m[1] -= x;
    m[2] += ds.beta[1] * x;
  }
  WHIP_INLINE double St(const double* f) const { return -f[1] + ds.beta[1] * f[2]; }
  // v x (S u) + (0, 0, beta' . u), with d' = R (u2, u1, 0) and 1 - d_z = ds.one_plus_cos.
  WHIP_INLINE void cross_S(const double* v, double x, double* out) const {
    const double u1 = ds.u[0], u2 = x;
    ds.u[1] = x;
    const Vec3 w(u1, -u2, ds.beta[0] * u1 + ds.beta[1] * u2);
    map3(out) = map3(v).cross(w);
    map3(out + 3) = map3(v + 3).cross(w);
    const Vec3 dd = direction_rate(ds, u1, u2);
    const double f = 1.0 / ds.one_plus_cos;
    const double beta1_rate = -(dd.x() + ds.d.x() * dd.z() * f) * f;
    const double beta2_rate = (dd.y() + ds.d.y() * dd.z() * f) * f;
    out[2] += beta1_rate * u1 + beta2_rate * u2;
  }
  void inertia_S(const SymInertia6& I, double* U) const { FullTransform::inertia_axis(I, axis(), U); }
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

}  // namespace whip::joints
