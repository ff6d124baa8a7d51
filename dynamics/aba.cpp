// ABA written once (RBDA Table 7.1: three passes over the tree), run in the
// model's representation; each joint's traits (dynamics/joint_traits.hpp)
// supply its transform, motion subspace, velocity-product terms and spring.
#include "dynamics/aba.hpp"

#include "dynamics/checks.hpp"
#include "dynamics/representation.hpp"

namespace whip {
namespace {

template <class Rep>
Status aba_passes(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
                  const AbaOptions& options) {
  using Body = typename Rep::Body;
  constexpr int d = Rep::dim;
  const int n = model.nv;
  Body* bodies = Rep::bodies(data);
  const int* parent = model.parent.data();
  data.singular_joint = -1;

  // Pass 1: v_i = X_i v_p + S_i qd_i, c_i = v_i x S_i qd_i, p_i = v_i x* I_i v_i, I^A_i = I_i.
  for (int i = 0; i < n; ++i) {
    Body& b = bodies[i];
    const Body* p = parent[i] >= 0 ? &bodies[parent[i]] : nullptr;
    Rep::visit(model, data, i, b, [&](auto& J) WHIP_LAMBDA_INLINE {
      J.calc(q.data() + model.joint[i].iq);
      if (!J.regular()) data.singular_joint = i;
      joint_velocity(J, p, qd[i], b);
      J.cross_S(b.v, qd[i], b.bias);
    });
    Rep::start_articulated(model, i, b);
  }
  if (data.singular_joint >= 0) return Status::singular;  // a direction node at theta = pi

  // Pass 2 (leaves to root): U_i = I^A_i S_i, D_i = S_i^T U_i, u_i = tau_i - S_i^T p_i;
  // the parent gains X^T (I^A - U D^-1 U^T) X and X^T (p + Ia c + U D^-1 u).
  bool singular = false;
  for (int i = n - 1; i >= 0 && !singular; --i) {
    Body& b = bodies[i];
    Rep::visit(model, data, i, b, [&](auto& J) WHIP_LAMBDA_INLINE {
      J.inertia_S(b.I, b.U);
      const double D = J.St(b.U) + (options.armature ? (*options.armature)[i] : 0.0);
      data.D[i] = D;
      if (!(D > Model::singular_pivot_ratio * model.pivot_scale[i])) {
        data.singular_joint = i;
        singular = true;
        return;
      }
      const double spring = J.spring(q.data() + model.joint[i].iq, model.stiffness[i]);  // -k q for a hinge
      const double u = tau[i] + spring - model.damping[i] * qd[i] - J.St(b.p);
      data.u[i] = u;
      const int p_i = parent[i];
      if (p_i < 0) return;
      const double inv_d = 1.0 / D;
      typename Rep::Inertia Ia = b.I;  // a local: the compiler keeps it in registers
      Rep::reduce(Ia, b.U, inv_d);
      double pa[d];
      Rep::articulated_bias(b, Ia, u * inv_d, pa);
      J.force_out(pa, bodies[p_i].p);
      J.inertia_out(Ia, bodies[p_i].I);
    });
  }
  if (singular) return Status::singular;

  // Pass 3: a'_i = X_i a_p + c_i, qdd_i = (u_i - U_i^T a'_i) / D_i, a_i = a'_i + S_i qdd_i.
  double a0[d];
  Rep::base_acceleration(model, options.base_acceleration, a0);
  for (int i = 0; i < n; ++i) {
    Body& b = bodies[i];
    const double* ap = parent[i] >= 0 ? bodies[parent[i]].a : a0;
    Rep::visit(model, data, i, b, [&](auto& J) WHIP_LAMBDA_INLINE {
      J.motion_in(ap, b.a);
      double ua = 0.0;
      for (int r = 0; r < d; ++r) {
        b.a[r] += b.bias[r];
        ua += b.U[r] * b.a[r];
      }
      const double qdd = (data.u[i] - ua) / data.D[i];
      data.qdd[i] = qdd;
      J.add_S(qdd, b.a);
    });
  }
  return Status::ok;
}

}  // namespace

Status aba(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
           const AbaOptions& options) {
  detail::check_data("aba", model, data);
  detail::check_size("aba", "q", q.size(), "model.nq", model.nq);
  detail::check_size("aba", "qd", qd.size(), "model.nv", model.nv);
  detail::check_size("aba", "tau", tau.size(), "model.nv", model.nv);
  if (options.armature) detail::check_size("aba", "armature", options.armature->size(), "model.nv", model.nv);
  return model.planar ? aba_passes<PlanarRep>(model, data, q, qd, tau, options)
                      : aba_passes<SpatialRep>(model, data, q, qd, tau, options);
}

}  // namespace whip
