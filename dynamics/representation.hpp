// The two representations the passes run in, chosen per model: spatial 6-D
// vectors (any hinge tree) or planar 3-D vectors (every hinge about -y in the
// x-z plane). A representation supplies the per-body operations that do not
// depend on the joint (the body's own inertia and bias forces, the rank-one
// reduction of an articulated inertia) and the visitor that hands each joint's
// traits object (dynamics/joint_traits.hpp) to a pass.
#pragma once
#include <Eigen/Core>

#include "core/data.hpp"
#include "core/model.hpp"
#include "dynamics/joint_visitor.hpp"

namespace whip {

struct SpatialRep {
  static constexpr int dim = 6;
  using Body = SpatialBody;
  using Inertia = SymInertia6;

  WHIP_INLINE static Body* bodies(Data& d) { return d.body6.data(); }
  template <class F>
  WHIP_INLINE static void visit(const Model& m, Data& d, int i, Body& b, F&& f) {
    const Joint& j = m.joint[i];
    const auto slot = static_cast<std::size_t>(j.slot);
    Mat3* E = j.kind == JointKind::general_hinge ? &d.general_rotation[slot] : nullptr;
    const bool ball = j.kind >= JointKind::ball_first;
    DirectionScratch* dir = j.slot >= 0 && j.kind != JointKind::general_hinge && !ball ? &d.direction[slot] : nullptr;
    joints::visit_spatial(j, b.c, b.s, E, dir, ball ? &d.ball[slot] : nullptr, f);
  }
  WHIP_INLINE static const Inertia& body_inertia(const Model& m, int i) { return m.body_sym[i]; }
  WHIP_INLINE static void base_acceleration(const Model& m, const Vec3& base, double* a0) {
    for (int r = 0; r < 3; ++r) {
      a0[r] = 0.0;
      a0[3 + r] = base[r] - m.gravity[r];
    }
  }
  // h = I v (RBDA eq. 2.63, inertia about the body origin from mass, com, Ic).
  WHIP_INLINE static void momentum(const Model& m, int i, const double* v, double* h) {
    const Inertia6View I{m.inertia[i]};
    I.apply(v, h);
  }
  // out = v x* f (RBDA eq. 2.32).
  WHIP_INLINE static void cross_force(const double* v, const double* f, double* out) {
    const auto w = joints::map3(v), l = joints::map3(v + 3), n = joints::map3(f), fl = joints::map3(f + 3);
    joints::map3(out) = w.cross(n) + l.cross(fl);
    joints::map3(out + 3) = w.cross(fl);
  }
  // p = v x* I v, and the articulated inertia starts as the body's (RBDA Table 7.1, first loop).
  WHIP_INLINE static void start_articulated(const Model& m, int i, Body& b) {
    if (m.joint[i].massless) {
      for (double& x : b.p) x = 0.0;
      b.I = SymInertia6{};
      return;
    }
    double h[6];
    momentum(m, i, b.v, h);
    cross_force(b.v, h, b.p);
    b.I = m.body_sym[i];
  }
  // f = I a + v x* I v (RBDA Table 5.1).
  WHIP_INLINE static void body_force(const Model& m, int i, const double* v, const double* a, double* f) {
    double h[6], ia[6];
    momentum(m, i, v, h);
    momentum(m, i, a, ia);
    cross_force(v, h, f);
    for (int r = 0; r < 6; ++r) f[r] += ia[r];
  }
  // I -= U U^T / D (RBDA eq. 7.43, Ia = I^A - U D^-1 U^T).
  WHIP_INLINE static void reduce(Inertia& I, const double* U, double inv_d) {
    for (int r = 0; r < 3; ++r) {
      const double gr = U[r] * inv_d, hr = U[3 + r] * inv_d;
      for (int c = r; c < 3; ++c) {
        I.A[sym_index(r, c)] -= gr * U[c];
        I.C[sym_index(r, c)] -= hr * U[3 + c];
      }
      for (int c = 0; c < 3; ++c) I.B[3 * r + c] -= gr * U[3 + c];
    }
  }
  // pa = p + Ia c + U (u / D) (RBDA eq. 7.44).
  WHIP_INLINE static void articulated_bias(const Body& b, const Inertia& Ia, double ud, double* pa) {
    const double* A = Ia.A;
    const double* B = Ia.B;
    const double* C = Ia.C;
    const double* c = b.bias;
    for (int r = 0; r < 3; ++r) {
      pa[r] = b.p[r] + A[sym_index(r, 0)] * c[0] + A[sym_index(r, 1)] * c[1] + A[sym_index(r, 2)] * c[2] +
              B[3 * r] * c[3] + B[3 * r + 1] * c[4] + B[3 * r + 2] * c[5] + b.U[r] * ud;
      pa[3 + r] = b.p[3 + r] + B[r] * c[0] + B[3 + r] * c[1] + B[6 + r] * c[2] + C[sym_index(r, 0)] * c[3] +
                  C[sym_index(r, 1)] * c[4] + C[sym_index(r, 2)] * c[5] + b.U[3 + r] * ud;
    }
  }

 private:
  struct Inertia6View {
    const whip::Inertia& I;
    WHIP_INLINE void apply(const double* v, double* h) const {
      const auto w = joints::map3(v);
      const auto l = joints::map3(v + 3);
      const Vec3 hl = I.mass * (l - I.com.cross(w));
      joints::map3(h) = I.inertia_com * w + I.com.cross(hl);
      joints::map3(h + 3) = hl;
    }
  };
};

struct PlanarRep {
  static constexpr int dim = 3;
  using Body = planar::Body;
  using Inertia = planar::Sym3;

  WHIP_INLINE static Body* bodies(Data& d) { return d.body3.data(); }
  template <class F>
  WHIP_INLINE static void visit(const Model& m, Data&, int i, Body& b, F&& f) {
    joints::PlanarHinge J{m.joint[i], b.c, b.s};
    f(J);
  }
  WHIP_INLINE static const Inertia& body_inertia(const Model& m, int i) { return m.planar_model.body_sym[i]; }
  WHIP_INLINE static void base_acceleration(const Model& m, const Vec3& base, double* a0) {
    a0[0] = 0.0;
    a0[1] = base.x() - m.planar_model.gravity.x();
    a0[2] = base.z() - m.planar_model.gravity.y();
  }
  WHIP_INLINE static void momentum(const Model& m, int i, const double* v, double* h) {
    const Inertia& b = m.planar_model.body_sym[i];
    h[0] = b.a00 * v[0] + b.a01 * v[1] + b.a02 * v[2];
    h[1] = b.a01 * v[0] + b.a11 * v[1] + b.a12 * v[2];
    h[2] = b.a02 * v[0] + b.a12 * v[1] + b.a22 * v[2];
  }
  WHIP_INLINE static void cross_force(const double* v, const double* f, double* out) {  // planar v x* f
    out[0] = v[1] * f[2] - v[2] * f[1];
    out[1] = -v[0] * f[2];
    out[2] = v[0] * f[1];
  }
  WHIP_INLINE static void start_articulated(const Model& m, int i, Body& b) {
    const Inertia& I = m.planar_model.body_sym[i];
    const double h1 = I.a01 * b.v[0] + I.a11 * b.v[1] + I.a12 * b.v[2];  // linear part of h = I v
    const double h2 = I.a02 * b.v[0] + I.a12 * b.v[1] + I.a22 * b.v[2];
    b.p[0] = b.v[1] * h2 - b.v[2] * h1;  // v x* h (the angular h0 drops out in 2-D)
    b.p[1] = -b.v[0] * h2;
    b.p[2] = b.v[0] * h1;
    b.I = I;
  }
  WHIP_INLINE static void body_force(const Model& m, int i, const double* v, const double* a, double* f) {
    double h[3], ia[3];
    momentum(m, i, v, h);
    momentum(m, i, a, ia);
    cross_force(v, h, f);
    for (int r = 0; r < 3; ++r) f[r] += ia[r];
  }
  WHIP_INLINE static void reduce(Inertia& I, const double* U, double inv_d) {
    const double g0 = U[0] * inv_d, g1 = U[1] * inv_d, g2 = U[2] * inv_d;
    I.a00 -= U[0] * g0;
    I.a01 -= U[0] * g1;
    I.a02 -= U[0] * g2;
    I.a11 -= U[1] * g1;
    I.a12 -= U[1] * g2;
    I.a22 -= U[2] * g2;
  }
  WHIP_INLINE static void articulated_bias(const Body& b, const Inertia& I, double ud, double* pa) {
    const double* c = b.bias;  // c[0] = 0 for a planar hinge, kept for generality
    pa[0] = b.p[0] + I.a00 * c[0] + I.a01 * c[1] + I.a02 * c[2] + b.U[0] * ud;
    pa[1] = b.p[1] + I.a01 * c[0] + I.a11 * c[1] + I.a12 * c[2] + b.U[1] * ud;
    pa[2] = b.p[2] + I.a02 * c[0] + I.a12 * c[1] + I.a22 * c[2] + b.U[2] * ud;
  }
};

// The outward velocity step every pass shares (RBDA Table 5.1, 7.1):
// v_i = X_i v_p + S_i qd_i, with v_p = 0 at the root (`parent` null).
template <class Joint, class Body>
WHIP_INLINE void joint_velocity(Joint& J, const Body* parent, double qd, Body& b) {
  if (parent) {
    J.motion_in(parent->v, b.v);
  } else {
    for (double& x : b.v) x = 0.0;
  }
  J.add_S(qd, b.v);
}

}  // namespace whip
