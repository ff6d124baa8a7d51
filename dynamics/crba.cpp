// CRBA written once (RBDA Table 6.2: composite inertias leaves to root, then
// each column F = I^c_i S_i carried up the path to the root), run in the
// model's representation with each joint's traits.
#include "dynamics/crba.hpp"

#include "dynamics/checks.hpp"
#include "dynamics/representation.hpp"

namespace whip {
namespace {

template <class Rep>
void crba_passes(const Model& model, Data& data, const VectorRef& q) {
  using Body = typename Rep::Body;
  constexpr int d = Rep::dim;
  const int n = model.nv;
  Body* bodies = Rep::bodies(data);
  const int* parent = model.parent.data();
  for (int i = 0; i < n; ++i) {
    Body& b = bodies[i];
    Rep::visit(model, data, i, b, [&](auto& J) WHIP_LAMBDA_INLINE { J.calc(q[i]); });
    b.I = Rep::body_inertia(model, i);
  }
  for (int i = n - 1; i >= 0; --i) {  // I^c_p += X_i^T I^c_i X_i
    if (parent[i] < 0) continue;
    Body& b = bodies[i];
    Rep::visit(model, data, i, b, [&](auto& J) WHIP_LAMBDA_INLINE { J.inertia_out(b.I, bodies[parent[i]].I); });
  }
  for (int i = 0; i < n; ++i) {
    double F[d];
    Rep::visit(model, data, i, bodies[i], [&](auto& J) WHIP_LAMBDA_INLINE {
      J.inertia_S(bodies[i].I, F);
      data.M(i, i) = J.St(F);
    });
    for (int j = i; parent[j] >= 0;) {  // F = X_j^T F, M_ij = S_j^T F
      double G[d] = {};
      Rep::visit(model, data, j, bodies[j], [&](auto& J) WHIP_LAMBDA_INLINE { J.force_out(F, G); });
      j = parent[j];
      for (int r = 0; r < d; ++r) F[r] = G[r];
      Rep::visit(model, data, j, bodies[j], [&](auto& J) WHIP_LAMBDA_INLINE { data.M(i, j) = data.M(j, i) = J.St(F); });
    }
  }
}

}  // namespace

const Eigen::MatrixXd& crba(const Model& model, Data& data, const VectorRef& q) {
  detail::check_data("crba", model, data);
  detail::check_size("crba", "q", q.size(), "model.nq", model.nq);
  if (model.planar)
    crba_passes<PlanarRep>(model, data, q);
  else
    crba_passes<SpatialRep>(model, data, q);
  return data.M;
}

}  // namespace whip
