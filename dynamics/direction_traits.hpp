// Joint traits of the direction node (core/direction_node.hpp): two bodies of
// one DOF each at the node's point, as the hinge2 node's two hinges. The first
// (massless) carries the rotation R(Q) and the rate u1 about body x; the
// second has the identity transform and the rate u2 about body -y. Both axes
// are constant in body coordinates, but the node's rates are one rotation
// w_b = (u1, -u2, 0), not two hinges in series: the node's bias acceleration is
// v x (S u) with v the node body's velocity (RBDA eq. 7.4, c_J = 0), which
// needs both rates. It is added once, at the second body, which sees both (the
// first records u1 in the node scratch in the same outward pass; its own bias
// is zero). Two hinges in series would add (S1 u1) x (S2 u2) more.
#pragma once
#include "core/direction_node.hpp"
#include "dynamics/joint_traits.hpp"

namespace whip::joints {

struct DirectionFirst : FullTransform {
  static constexpr int nq = 4, nv = 1;
  DirectionScratch& ds;

  void calc(const double* q) { direction_calc(q, ds); }  // E = R(Q)^T lives in ds
  // Only a sprung node is singular, at theta = pi (core/direction_node.hpp).
  WHIP_INLINE bool regular() const { return !joint.sprung || ds.one_plus_cos > Model::singular_direction; }
  WHIP_INLINE double spring(const double*, double k) const { return direction_spring(ds, k, 0); }
  WHIP_INLINE Vec3 axis() const { return Vec3::UnitX(); }
  WHIP_INLINE void add_S(double x, double* m) const { m[0] += x; }
  WHIP_INLINE double St(const double* f) const { return f[0]; }
  WHIP_INLINE void cross_S(const double*, double x, double* out) const {
    ds.u1 = x;
    for (int r = 0; r < 6; ++r) out[r] = 0.0;
  }
  void inertia_S(const SymInertia6& I, double* U) const { inertia_axis(I, axis(), U); }
};

struct DirectionSecond : IdentityTransform {
  static constexpr int nq = 0, nv = 1;
  DirectionScratch& ds;

  WHIP_INLINE void calc(const double*) const {}  // the first body computed the node's geometry
  WHIP_INLINE bool regular() const { return true; }
  WHIP_INLINE double spring(const double*, double k) const { return direction_spring(ds, k, 1); }
  WHIP_INLINE Vec3 axis() const { return Vec3(0.0, -1.0, 0.0); }
  WHIP_INLINE void add_S(double x, double* m) const { m[1] -= x; }
  WHIP_INLINE double St(const double* f) const { return -f[1]; }
  // v x (S u) for the whole node, S u = (u1, -u2, 0).
  WHIP_INLINE void cross_S(const double* v, double x, double* out) const {
    const Vec3 w(ds.u1, -x, 0.0);
    map3(out) = map3(v).cross(w);
    map3(out + 3) = map3(v + 3).cross(w);
  }
  void inertia_S(const SymInertia6& I, double* U) const { FullTransform::inertia_axis(I, axis(), U); }
};

}  // namespace whip::joints
