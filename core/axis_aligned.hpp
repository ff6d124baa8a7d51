// Data of the axis-aligned fast path: every hinge about +-e_K and every joint
// origin 0 or on a coordinate axis, which covers the spatial arm and whip.
// Articulated inertias are kept as symmetric blocks [A B; B^T C] (21 numbers).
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

// Hinge about sign * e_axis at `offset` * e_origin_axis in the parent frame
// (origin_axis = -1: at the parent's origin).
struct AxisJoint {
  int kernel = 0;  // 4 * axis + (origin_axis + 1): selects the compiled kernel
  double sign = 1.0;
  double offset = 0.0;
  bool massless = false;  // the body carries no inertia (e.g. between a node's two hinges)
};

// Per-body scratch of the axis-aligned ABA, kept together for locality.
struct AxisAbaBody {
  double c = 1.0, s = 0.0;  // cos q, sign * sin q
  double v[6] = {0, 0, 0, 0, 0, 0};
  double bias[6] = {0, 0, 0, 0, 0, 0};  // c_i = v_i x (S qd)
  double p[6] = {0, 0, 0, 0, 0, 0};     // articulated bias force
  double a[6] = {0, 0, 0, 0, 0, 0};
  double U[6] = {0, 0, 0, 0, 0, 0};     // I^A S
  SymInertia6 I;                        // articulated inertia
};

}  // namespace whip
