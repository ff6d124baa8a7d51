// The momentum pass written once: body velocities outward, subtree momenta
// H_i = I_i v_i + sum_children X^T H_c inward, in the model's representation.
#include "dynamics/momentum.hpp"

#include "dynamics/checks.hpp"
#include "dynamics/representation.hpp"

namespace whip {
namespace {

template <class Rep>
void momentum_passes(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                     Eigen::Ref<Eigen::VectorXd> p, Eigen::Ref<Eigen::VectorXd> dT) {
  using Body = typename Rep::Body;
  constexpr int d = Rep::dim;
  const int n = model.nv;
  Body* bodies = Rep::bodies(data);
  const int* parent = model.parent.data();
  for (int i = 0; i < n; ++i) {
    Body& b = bodies[i];
    const Body* par = parent[i] >= 0 ? &bodies[parent[i]] : nullptr;
    Rep::visit(model, data, i, b, [&](auto& J) WHIP_LAMBDA_INLINE {
      J.calc(q[i]);
      joint_velocity(J, par, qd[i], b);
    });
    Rep::momentum(model, i, b.v, b.p);
  }
  for (int i = n - 1; i >= 0; --i) {
    Body& b = bodies[i];
    Rep::visit(model, data, i, b, [&](auto& J) WHIP_LAMBDA_INLINE {
      double t[d];
      Rep::cross_force(b.v, b.p, t);
      p[i] = J.St(b.p);
      dT[i] = -J.St(t);
      if (parent[i] >= 0) J.force_out(b.p, bodies[parent[i]].p);
    });
  }
}

}  // namespace

void momentum_and_kinetic_gradient(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                                   Eigen::Ref<Eigen::VectorXd> p, Eigen::Ref<Eigen::VectorXd> dT_dq) {
  const char* who = "momentum_and_kinetic_gradient";
  detail::check_data(who, model, data);
  detail::check_size(who, "q", q.size(), "model.nq", model.nq);
  detail::check_size(who, "qd", qd.size(), "model.nv", model.nv);
  detail::check_size(who, "p", p.size(), "model.nv", model.nv);
  detail::check_size(who, "dT_dq", dT_dq.size(), "model.nv", model.nv);
  if (model.planar)
    momentum_passes<PlanarRep>(model, data, q, qd, p, dT_dq);
  else
    momentum_passes<SpatialRep>(model, data, q, qd, p, dT_dq);
}

}  // namespace whip
