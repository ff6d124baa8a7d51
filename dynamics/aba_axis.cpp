// ABA for axis-aligned models (the spatial arm and whip): each hinge turns about
// +-e_K and each joint origin lies on e_T or at the parent's origin, so every
// transform is one coordinate rotation and one axis shift. Kernels are compiled
// per (K, T); articulated inertias are symmetric blocks (core/axis_aligned.hpp).
// It is the general path (aba_general) written out; tests/test_aba_paths.cpp
// checks the two against each other.
#include <cmath>

#include "dynamics/aba.hpp"
#include "dynamics/aba_detail.hpp"

namespace whip {
namespace {

struct M3 {
  double m[3][3];
};

inline M3 unpack_sym(const double* S) {
  M3 o;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) o.m[r][c] = S[sym_index(r, c)];
  return o;
}

// v -> E v and v -> E^T v for E^T the rotation by (c, s) about e_K.
template <int K>
inline void rotate_in(const double* v, double* out, double c, double s) {
  constexpr int i = (K + 1) % 3, j = (K + 2) % 3;
  out[K] = v[K];
  out[i] = c * v[i] + s * v[j];
  out[j] = -s * v[i] + c * v[j];
}
template <int K>
inline void rotate_out(const double* v, double* out, double c, double s) {
  constexpr int i = (K + 1) % 3, j = (K + 2) % 3;
  out[K] = v[K];
  out[i] = c * v[i] - s * v[j];
  out[j] = s * v[i] + c * v[j];
}

// R S R^T for symmetric S and R = E^T (rotation about e_K).
template <int K>
inline M3 rotate_sym(const double* S, double c, double s) {
  constexpr int i = (K + 1) % 3, j = (K + 2) % 3;
  const double a = S[sym_index(i, i)], b = S[sym_index(i, j)], d = S[sym_index(j, j)];
  const double ki = S[sym_index(K, i)], kj = S[sym_index(K, j)];
  const double cc = c * c, ss = s * s, cs = c * s;
  M3 o;
  o.m[K][K] = S[sym_index(K, K)];
  o.m[K][i] = o.m[i][K] = c * ki - s * kj;
  o.m[K][j] = o.m[j][K] = s * ki + c * kj;
  o.m[i][i] = cc * a - 2.0 * cs * b + ss * d;
  o.m[j][j] = ss * a + 2.0 * cs * b + cc * d;
  o.m[i][j] = o.m[j][i] = cs * (a - d) + (cc - ss) * b;
  return o;
}

// R B R^T for a general 3x3 B (row-major).
template <int K>
inline M3 rotate_general(const double* B, double c, double s) {
  constexpr int i = (K + 1) % 3, j = (K + 2) % 3;
  double rows[3][3];
  for (int col = 0; col < 3; ++col) {
    rows[K][col] = B[3 * K + col];
    rows[i][col] = c * B[3 * i + col] - s * B[3 * j + col];
    rows[j][col] = s * B[3 * i + col] + c * B[3 * j + col];
  }
  M3 o;
  for (int r = 0; r < 3; ++r) {
    o.m[r][K] = rows[r][K];
    o.m[r][i] = c * rows[r][i] - s * rows[r][j];
    o.m[r][j] = s * rows[r][i] + c * rows[r][j];
  }
  return o;
}

// w -> w x (e_K x): the two non-zero components of (w x e_K) scaled by `scale`.
template <int K>
inline void cross_axis(const double* w, double* out, double scale) {
  constexpr int i = (K + 1) % 3, j = (K + 2) % 3;
  out[K] = 0.0;
  out[i] = scale * w[j];
  out[j] = -scale * w[i];
}

// Motion seen at the child origin, parent orientation: v_lin - r x w, r = d e_T.
template <int T>
inline void shift_motion(const double* m, double* lin, double d) {
  lin[0] = m[3];
  lin[1] = m[4];
  lin[2] = m[5];
  if constexpr (T >= 0) {
    constexpr int P = (T + 1) % 3, Q = (T + 2) % 3;  // e_T x w = (P: -w_Q, Q: w_P)
    lin[P] += d * m[Q];
    lin[Q] -= d * m[P];
  }
}

// Parent motion -> child motion: X m.
template <int K, int T>
inline void apply_motion(const double* m, double* out, double c, double s, double d) {
  double lin[3];
  shift_motion<T>(m, lin, d);
  rotate_in<K>(m, out, c, s);
  rotate_in<K>(lin, out + 3, c, s);
}

template <int K, int T>
inline void velocity_kernel(const Model& model, const AxisJoint& joint, AxisAbaBody& b, const AxisAbaBody* parent,
                            int index, double qd) {
  const double w = joint.sign * qd;
  if (parent) {
    apply_motion<K, T>(parent->v, b.v, b.c, b.s, joint.offset);
  } else {
    for (double& x : b.v) x = 0.0;
  }
  b.v[K] += w;
  cross_axis<K>(b.v, b.bias, w);  // c = v x (S qd), S = [e_K; 0]
  cross_axis<K>(b.v + 3, b.bias + 3, w);
  if (joint.massless) {
    for (double& x : b.p) x = 0.0;
    b.I = SymInertia6{};
    return;
  }
  const Eigen::Map<const Vec3> ang(b.v), lin(b.v + 3);
  const Inertia& I = model.inertia[index];
  const Vec3 hl = I.mass * (lin - I.com.cross(ang));  // h = I v
  const Vec3 ha = I.inertia_com * ang + I.com.cross(hl);
  Eigen::Map<Vec3> pa(b.p), pl(b.p + 3);  // v x* h
  pa = ang.cross(ha) + lin.cross(hl);
  pl = ang.cross(hl);
  b.I = model.body_sym[index];
}

// Backward step of body b into its parent: D, u, then parent += X^T Ia X and
// parent bias += X^T (p + Ia c + U u / D).
template <int K, int T>
inline void inertia_kernel(AxisAbaBody& b, AxisAbaBody& parent, double sign, double d, double inv_d, double u) {
  constexpr int i = (K + 1) % 3, j = (K + 2) % 3;
  double* A = b.I.A;
  double* B = b.I.B;
  double* C = b.I.C;
  double ua[3], ub[3];  // U / sign: A e_K and B^T e_K
  for (int r = 0; r < 3; ++r) {
    ua[r] = A[sym_index(r, K)];
    ub[r] = B[3 * K + r];
  }
  // Ia = I^A - U U^T / D (sign^2 = 1)
  for (int r = 0; r < 3; ++r) {
    const double gr = ua[r] * inv_d, hr = ub[r] * inv_d;
    for (int c = r; c < 3; ++c) {
      A[sym_index(r, c)] -= gr * ua[c];
      C[sym_index(r, c)] -= hr * ub[c];
    }
    for (int c = 0; c < 3; ++c) B[3 * r + c] -= gr * ub[c];
  }
  // pa = p + Ia c + U u / D; c is zero in component K of both halves.
  const double cw_i = b.bias[i], cw_j = b.bias[j], cl_i = b.bias[3 + i], cl_j = b.bias[3 + j];
  const double ud = sign * u * inv_d;
  double pa[6];
  for (int r = 0; r < 3; ++r) {
    pa[r] = b.p[r] + A[sym_index(r, i)] * cw_i + A[sym_index(r, j)] * cw_j + B[3 * r + i] * cl_i +
            B[3 * r + j] * cl_j + ua[r] * ud;
    pa[3 + r] = b.p[3 + r] + B[3 * i + r] * cw_i + B[3 * j + r] * cw_j + C[sym_index(r, i)] * cl_i +
                C[sym_index(r, j)] * cl_j + ub[r] * ud;
  }
  // Rotate to the parent's orientation.
  const M3 Ar = rotate_sym<K>(A, b.c, b.s);
  const M3 Br = rotate_general<K>(B, b.c, b.s);
  const M3 Cr = rotate_sym<K>(C, b.c, b.s);
  double n[3], f[3];
  rotate_out<K>(pa, n, b.c, b.s);
  rotate_out<K>(pa + 3, f, b.c, b.s);
  SymInertia6& P = parent.I;
  for (int r = 0; r < 3; ++r)
    for (int c = r; c < 3; ++c) P.C[sym_index(r, c)] += Cr.m[r][c];
  if constexpr (T < 0) {
    for (int r = 0; r < 3; ++r) {
      for (int c = r; c < 3; ++c) P.A[sym_index(r, c)] += Ar.m[r][c];
      for (int c = 0; c < 3; ++c) P.B[3 * r + c] += Br.m[r][c];
      parent.p[r] += n[r];
      parent.p[3 + r] += f[r];
    }
  } else {
    // Shift by r = d e_T: [A + rx B^T - W rx, W; W^T, C] with W = B + rx C.
    constexpr int Pi = (T + 1) % 3, Qi = (T + 2) % 3;  // rx rows: P = -d row Q, Q = d row P
    M3 W = Br;
    for (int c = 0; c < 3; ++c) {
      W.m[Pi][c] -= d * Cr.m[Qi][c];
      W.m[Qi][c] += d * Cr.m[Pi][c];
    }
    auto rx_bt = [&](int r, int c) {  // (rx B^T)(r, c)
      return r == Pi ? -d * Br.m[c][Qi] : (r == Qi ? d * Br.m[c][Pi] : 0.0);
    };
    auto w_rx = [&](int r, int c) {  // (W rx)(r, c)
      return c == Pi ? d * W.m[r][Qi] : (c == Qi ? -d * W.m[r][Pi] : 0.0);
    };
    for (int r = 0; r < 3; ++r) {
      for (int c = r; c < 3; ++c) P.A[sym_index(r, c)] += Ar.m[r][c] + rx_bt(r, c) - w_rx(r, c);
      for (int c = 0; c < 3; ++c) P.B[3 * r + c] += W.m[r][c];
    }
    n[Pi] -= d * f[Qi];  // n += r x f
    n[Qi] += d * f[Pi];
    for (int r = 0; r < 3; ++r) {
      parent.p[r] += n[r];
      parent.p[3 + r] += f[r];
    }
  }
}

template <int K, int T>
inline double acceleration_kernel(AxisAbaBody& b, const double* parent_a, double sign, double d, double u,
                                  double inv_d) {
  apply_motion<K, T>(parent_a, b.a, b.c, b.s, d);
  for (int r = 0; r < 6; ++r) b.a[r] += b.bias[r];
  double ua = 0.0;
  for (int r = 0; r < 6; ++r) ua += b.U[r] * b.a[r];
  const double qdd = (u - ua) * inv_d;
  b.a[K] += sign * qdd;
  return qdd;
}

#define WHIP_AXIS_KERNELS(X) \
  X(0, -1) X(0, 0) X(0, 1) X(0, 2) X(1, -1) X(1, 0) X(1, 1) X(1, 2) X(2, -1) X(2, 0) X(2, 1) X(2, 2)

}  // namespace

Status aba_axis_aligned(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                        const VectorRef& tau, const AbaOptions& options) {
  const int n = model.nv;
  AxisAbaBody* bodies = data.aba6.data();
  const AxisJoint* joints = model.axis_joint.data();
  const int* parent = model.parent.data();
  data.singular_joint = -1;

  for (int i = 0; i < n; ++i) {  // velocities, bias accelerations and forces
    AxisAbaBody& b = bodies[i];
    const double qi = q[i];  // one sincos
    const double c = std::cos(qi), s = std::sin(qi);
    b.c = c;
    b.s = joints[i].sign * s;
    const AxisAbaBody* p = parent[i] >= 0 ? &bodies[parent[i]] : nullptr;
    switch (joints[i].kernel) {
#define WHIP_CASE(K, T) \
  case 4 * K + T + 1: velocity_kernel<K, T>(model, joints[i], b, p, i, qd[i]); break;
      WHIP_AXIS_KERNELS(WHIP_CASE)
#undef WHIP_CASE
    }
  }

  for (int i = n - 1; i >= 0; --i) {  // articulated inertias
    AxisAbaBody& b = bodies[i];
    const AxisJoint& joint = joints[i];
    const int k = joint.kernel / 4;
    for (int r = 0; r < 3; ++r) {  // U = I^A S, S = sign [e_k; 0]
      b.U[r] = joint.sign * b.I.A[sym_index(r, k)];
      b.U[3 + r] = joint.sign * b.I.B[3 * k + r];
    }
    data.D[i] = b.I.A[sym_index(k, k)] + detail::armature_of(options, i);
    if (detail::is_singular(model, data, i)) return Status::singular;
    data.u[i] = tau[i] - model.stiffness[i] * q[i] - model.damping[i] * qd[i] - joint.sign * b.p[k];
    const int p = parent[i];
    if (p < 0) continue;
    const double inv_d = 1.0 / data.D[i];
    switch (joint.kernel) {
#define WHIP_CASE(K, T) \
  case 4 * K + T + 1: inertia_kernel<K, T>(b, bodies[p], joint.sign, joint.offset, inv_d, data.u[i]); break;
      WHIP_AXIS_KERNELS(WHIP_CASE)
#undef WHIP_CASE
    }
  }

  double a0[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (int r = 0; r < 3; ++r) a0[3 + r] = options.base_acceleration[r] - model.gravity[r];
  for (int i = 0; i < n; ++i) {  // accelerations
    AxisAbaBody& b = bodies[i];
    const AxisJoint& joint = joints[i];
    const double* ap = parent[i] >= 0 ? bodies[parent[i]].a : a0;
    const double inv_d = 1.0 / data.D[i];
    switch (joint.kernel) {
#define WHIP_CASE(K, T)                                                                                    \
  case 4 * K + T + 1:                                                                                      \
    data.qdd[i] = acceleration_kernel<K, T>(b, ap, joint.sign, joint.offset, data.u[i], inv_d); \
    break;
      WHIP_AXIS_KERNELS(WHIP_CASE)
#undef WHIP_CASE
    }
  }
  return Status::ok;
}

}  // namespace whip
