// RNEA written once (RBDA Table 5.1: an outward pass for velocities,
// accelerations and body forces, an inward pass for the joint forces), run in
// the model's representation with each joint's traits.
#include "dynamics/rnea.hpp"

#include "dynamics/checks.hpp"
#include "dynamics/representation.hpp"

namespace whip {
namespace {

template <class Rep>
void rnea_passes(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const VectorRef& qdd,
                 const Vec3& base_acceleration) {
  using Body = typename Rep::Body;
  constexpr int d = Rep::dim;
  const int n = model.nv;
  Body* bodies = Rep::bodies(data);
  const int* parent = model.parent.data();
  double a0[d];
  Rep::base_acceleration(model, base_acceleration, a0);
  // v_i = X_i v_p + S_i qd_i, a_i = X_i a_p + S_i qdd_i + v_i x S_i qd_i, f_i = I_i a_i + v_i x* I_i v_i.
  for (int i = 0; i < n; ++i) {
    Body& b = bodies[i];
    const Body* p = parent[i] >= 0 ? &bodies[parent[i]] : nullptr;
    Rep::visit(model, data, i, b, [&](auto& J) WHIP_LAMBDA_INLINE {
      J.calc(q.data() + model.joint[i].iq);
      joint_velocity(J, p, qd[i], b);
      J.motion_in(p ? p->a : a0, b.a);
      J.cross_S(b.v, qd[i], b.bias);
      for (int r = 0; r < d; ++r) b.a[r] += b.bias[r];
      J.add_S(qdd[i], b.a);
    });
    Rep::body_force(model, i, b.v, b.a, b.p);
  }
  // tau_i = S_i^T f_i - spring_i + b qd (a hinge's spring: -k q), f_p += X_i^T f_i.
  for (int i = n - 1; i >= 0; --i) {
    Body& b = bodies[i];
    Rep::visit(model, data, i, b, [&](auto& J) WHIP_LAMBDA_INLINE {
      const double spring = J.spring(q.data() + model.joint[i].iq, model.stiffness[i]);
      data.tau[i] = J.St(b.p) - spring + model.damping[i] * qd[i];
      if (parent[i] >= 0) J.force_out(b.p, bodies[parent[i]].p);
    });
  }
}

}  // namespace

const Eigen::VectorXd& rnea(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd,
                            const VectorRef& qdd, const Vec3& base_acceleration) {
  detail::check_data("rnea", model, data);
  detail::check_size("rnea", "q", q.size(), "model.nq", model.nq);
  detail::check_size("rnea", "qd", qd.size(), "model.nv", model.nv);
  detail::check_size("rnea", "qdd", qdd.size(), "model.nv", model.nv);
  if (model.planar)
    rnea_passes<PlanarRep>(model, data, q, qd, qdd, base_acceleration);
  else
    rnea_passes<SpatialRep>(model, data, q, qd, qdd, base_acceleration);
  return data.tau;
}

const Eigen::VectorXd& bias_torques(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  return rnea(model, data, q, qd, data.zeros);
}

}  // namespace whip
