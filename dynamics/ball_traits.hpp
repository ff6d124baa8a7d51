// Joint traits of the ball joint (core/ball_joint.hpp): three bodies of one
// rate each at the joint's point. The first carries the rotation R(Q) and the
// rate u1 about body x; the second and third have the identity transform and
// the rates u2 about body y and u3 about body z. The rates are one rotation
// w_b = (u1, u2, u3), so the joint's bias acceleration is v x (S u), v the
// third body's velocity (RBDA eq. 7.4, c_J = 0), added once at the third body;
// the first two record their rates in the scratch in the same outward pass and
// add no bias (hinges in series would add (S1 u1) x (S2 u2) and more). As the
// direction node's parts (dynamics/direction_traits.hpp).
#pragma once
#include "core/ball_joint.hpp"
#include "dynamics/joint_traits.hpp"

namespace whip::joints {

struct BallFirst : FullTransform {
  static constexpr int nq = 4, nv = 1;
  BallScratch& bs;

  void calc(const double* q) { ball_calc(q, bs); }  // E = R(Q)^T lives in bs
  WHIP_INLINE bool regular() const { return true; }
  WHIP_INLINE double spring(const double*, double) const { return 0.0; }  // k = 0 (core/model.cpp)
  WHIP_INLINE void add_S(double x, double* m) const { m[0] += x; }
  WHIP_INLINE double St(const double* f) const { return f[0]; }
  WHIP_INLINE void cross_S(const double*, double x, double* out) const {
    bs.u1 = x;
    for (int r = 0; r < 6; ++r) out[r] = 0.0;
  }
  void inertia_S(const SymInertia6& I, double* U) const { inertia_axis(I, Vec3::UnitX(), U); }
};

struct BallSecond : IdentityTransform {
  static constexpr int nq = 0, nv = 1;
  BallScratch& bs;

  WHIP_INLINE void calc(const double*) const {}  // the first body computed the joint's rotation
  WHIP_INLINE bool regular() const { return true; }
  WHIP_INLINE double spring(const double*, double) const { return 0.0; }
  WHIP_INLINE void add_S(double x, double* m) const { m[1] += x; }
  WHIP_INLINE double St(const double* f) const { return f[1]; }
  WHIP_INLINE void cross_S(const double*, double x, double* out) const {
    bs.u2 = x;
    for (int r = 0; r < 6; ++r) out[r] = 0.0;
  }
  void inertia_S(const SymInertia6& I, double* U) const { FullTransform::inertia_axis(I, Vec3::UnitY(), U); }
};

struct BallThird : IdentityTransform {
  static constexpr int nq = 0, nv = 1;
  BallScratch& bs;

  WHIP_INLINE void calc(const double*) const {}
  WHIP_INLINE bool regular() const { return true; }
  WHIP_INLINE double spring(const double*, double) const { return 0.0; }
  WHIP_INLINE void add_S(double x, double* m) const { m[2] += x; }
  WHIP_INLINE double St(const double* f) const { return f[2]; }
  // v x (S u) for the whole joint, S u = (u1, u2, u3).
  WHIP_INLINE void cross_S(const double* v, double x, double* out) const {
    const Vec3 w(bs.u1, bs.u2, x);
    map3(out) = map3(v).cross(w);
    map3(out + 3) = map3(v + 3).cross(w);
  }
  void inertia_S(const SymInertia6& I, double* U) const { FullTransform::inertia_axis(I, Vec3::UnitZ(), U); }
};

}  // namespace whip::joints
