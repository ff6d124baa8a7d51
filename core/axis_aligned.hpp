// Storage of the spatial (6-D) passes: inertias as symmetric blocks
// [A B; B^T C] (21 numbers) and the per-body scratch.
#pragma once
#include <cstdint>

#include "core/spatial.hpp"

namespace whip {

// Index of (r, c) in a symmetric 3x3 kept as (00, 11, 22, 01, 02, 12).
constexpr int sym_index(int r, int c) { return r == c ? r : 2 + r + c; }

struct SymInertia6 {
  double A[6] = {0, 0, 0, 0, 0, 0};  // angular-angular, symmetric
  double B[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};  // angular-linear, row-major
  double C[6] = {0, 0, 0, 0, 0, 0};  // linear-linear, symmetric

  static SymInertia6 from(const Mat6& m) {
    SymInertia6 s;
    for (int r = 0; r < 3; ++r)
      for (int c = r; c < 3; ++c) {
        s.A[sym_index(r, c)] = m(r, c);
        s.C[sym_index(r, c)] = m(3 + r, 3 + c);
      }
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) s.B[3 * r + c] = m(r, 3 + c);
    return s;
  }
};

// Per-body scratch of the spatial (6-D) passes, kept together for locality.
// c, s: the joint's rotation (cos q, sign sin q for an axis hinge; unused by a
// general hinge, whose rotation lives in Data::general_rotation).
struct SpatialBody {
  double c = 1.0, s = 0.0;
  double v[6] = {0, 0, 0, 0, 0, 0};     // body velocity
  double bias[6] = {0, 0, 0, 0, 0, 0};  // c_i = v_i x (S qd)
  double p[6] = {0, 0, 0, 0, 0, 0};     // bias / body / subtree force
  double a[6] = {0, 0, 0, 0, 0, 0};     // body acceleration
  double U[6] = {0, 0, 0, 0, 0, 0};     // I^A S
  SymInertia6 I;                        // articulated or composite inertia
};

}  // namespace whip
