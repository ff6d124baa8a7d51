// Planar ABA in body coordinates, written out in scalars: motion [w; vx; vz]
// in the x-z plane, articulated inertias as symmetric 3x3 (6 numbers). Each
// line is the 3-vector spatial algebra of core/planar.hpp expanded by hand;
// the general path (aba_general) checks it in tests/test_planar_paths.cpp.
// A world-frame variant was tried: no faster, and less accurate for long
// chains (its inertias carry |x|^2 about the origin).
#include <cmath>

#include "dynamics/aba.hpp"
#include "dynamics/aba_detail.hpp"

namespace whip {

Status aba_planar(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
                  const AbaOptions& options) {
  const PlanarModel& pm = model.planar_model;
  const int n = model.nv;
  planar::AbaScratch* J = data.aba2.data();
  const int* parent = model.parent.data();
  data.singular_joint = -1;

  for (int i = 0; i < n; ++i) {  // velocities, velocity-product accelerations, bias forces
    planar::AbaScratch& j = J[i];
    const double c = std::cos(q[i]), s = std::sin(q[i]);
    j.c = c;
    j.s = s;
    const double w = qd[i];
    double v0 = w, v1 = 0.0, v2 = 0.0;
    if (parent[i] >= 0) {
      const double* vp = J[parent[i]].v;
      const double rx = pm.placement[i].x(), rz = pm.placement[i].y();
      const double tx = vp[1] - vp[0] * rz, tz = vp[2] + vp[0] * rx;  // v + w x r
      v0 = vp[0] + w;
      v1 = c * tx + s * tz;
      v2 = -s * tx + c * tz;
    }
    j.v[0] = v0;
    j.v[1] = v1;
    j.v[2] = v2;
    j.bias[0] = 0.0;  // v x (S qd), S = [1 0 0]
    j.bias[1] = w * v2;
    j.bias[2] = -w * v1;
    const planar::Sym3& b = pm.body_sym[i];
    const double h1 = b.a01 * v0 + b.a11 * v1 + b.a12 * v2;  // linear part of h = I v
    const double h2 = b.a02 * v0 + b.a12 * v1 + b.a22 * v2;
    j.p[0] = v1 * h2 - v2 * h1;  // v x* h (the angular h0 drops out in 2-D)
    j.p[1] = -v0 * h2;
    j.p[2] = v0 * h1;
    j.I = b;
  }

  for (int i = n - 1; i >= 0; --i) {  // articulated inertias and bias forces
    planar::AbaScratch& j = J[i];
    const planar::Sym3& A = j.I;
    data.D[i] = A.a00 + detail::armature_of(options, i);  // U = A e_0
    if (detail::is_singular(model, data, i)) return Status::singular;
    data.u[i] = tau[i] - model.stiffness[i] * q[i] - model.damping[i] * qd[i] - j.p[0];
    const int p = parent[i];
    if (p < 0) continue;
    const double inv_d = 1.0 / data.D[i];
    const double g0 = A.a00 * inv_d, g1 = A.a01 * inv_d, g2 = A.a02 * inv_d;
    // Ia = A - U U^T / D
    const double i00 = A.a00 - A.a00 * g0, i01 = A.a01 - A.a00 * g1, i02 = A.a02 - A.a00 * g2;
    const double i11 = A.a11 - A.a01 * g1, i12 = A.a12 - A.a01 * g2, i22 = A.a22 - A.a02 * g2;
    // pa = p + Ia c + U u / D, with c = [0, b1, b2]
    const double uD = data.u[i] * inv_d;
    const double b1 = j.bias[1], b2 = j.bias[2];
    const double f0 = j.p[0] + i01 * b1 + i02 * b2 + A.a00 * uD;
    const double f1 = j.p[1] + i11 * b1 + i12 * b2 + A.a01 * uD;
    const double f2 = j.p[2] + i12 * b1 + i22 * b2 + A.a02 * uD;
    // X^T Ia X (planar::Transform::transpose_congruence written out)
    const double c = j.c, s = j.s;
    const double rx = pm.placement[i].x(), rz = pm.placement[i].y();
    const double ax = -c * rz + s * rx, az = s * rz + c * rx;  // E perp(r)
    const double e0 = i01 + i11 * ax + i12 * az, e1 = i02 + i12 * ax + i22 * az;
    const double cc = c * c, ss = s * s, cs = c * s;
    planar::Sym3& P = J[p].I;
    P.a00 += i00 + ax * (i01 + e0) + az * (i02 + e1);
    P.a01 += c * e0 - s * e1;
    P.a02 += s * e0 + c * e1;
    P.a11 += cc * i11 - 2.0 * cs * i12 + ss * i22;
    P.a22 += ss * i11 + 2.0 * cs * i12 + cc * i22;
    P.a12 += cs * (i11 - i22) + (cc - ss) * i12;
    // X^T pa
    const double fx = c * f1 - s * f2, fz = s * f1 + c * f2;
    double* pp = J[p].p;
    pp[0] += f0 + rx * fz - rz * fx;
    pp[1] += fx;
    pp[2] += fz;
  }

  const double base_x = options.base_acceleration.x() - pm.gravity.x();
  const double base_z = options.base_acceleration.z() - pm.gravity.y();
  for (int i = 0; i < n; ++i) {  // accelerations
    planar::AbaScratch& j = J[i];
    double A0 = 0.0, A1 = base_x, A2 = base_z;
    if (parent[i] >= 0) {
      const double* ap = J[parent[i]].a;
      A0 = ap[0];
      A1 = ap[1];
      A2 = ap[2];
    }
    const double rx = pm.placement[i].x(), rz = pm.placement[i].y();
    const double tx = A1 - A0 * rz, tz = A2 + A0 * rx;
    const double a1 = j.c * tx + j.s * tz + j.bias[1];
    const double a2 = -j.s * tx + j.c * tz + j.bias[2];
    const double qdd = (data.u[i] - (j.I.a00 * A0 + j.I.a01 * a1 + j.I.a02 * a2)) / data.D[i];
    data.qdd[i] = qdd;
    j.a[0] = A0 + qdd;
    j.a[1] = a1;
    j.a[2] = a2;
  }
  return Status::ok;
}

}  // namespace whip
