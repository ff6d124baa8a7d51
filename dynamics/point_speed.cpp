#include "dynamics/point_speed.hpp"

#include <cmath>

#include "dynamics/checks.hpp"
#include "dynamics/representation.hpp"

namespace whip {
namespace {

// v_lin + w x r in body coordinates: spatial [w; v], planar [w; vx; vz] with w
// about -y (core/planar.hpp), where w x r = (-w r_z, w r_x) in (x, z).
double point_speed_of(const SpatialRep&, const double* v, const Vec3& r) {
  const Vec3 w(v[0], v[1], v[2]);
  return (Vec3(v[3], v[4], v[5]) + w.cross(r)).norm();
}
double point_speed_of(const PlanarRep&, const double* v, const Vec3& r) {
  return std::hypot(v[1] - v[0] * r.z(), v[2] + v[0] * r.x());
}

template <class Rep>
double speed_pass(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, int body, const Vec3& local) {
  using Body = typename Rep::Body;
  Body* bodies = Rep::bodies(data);
  const int* parent = model.parent.data();
  for (int i = 0; i <= body; ++i) {  // parents precede children: bodies 0..body hold the path
    Body& b = bodies[i];
    const Body* p = parent[i] >= 0 ? &bodies[parent[i]] : nullptr;
    Rep::visit(model, data, i, b, [&](auto& J) WHIP_LAMBDA_INLINE {
      J.calc(q.data() + model.joint[i].iq);
      joint_velocity(J, p, qd[i], b);
    });
  }
  return point_speed_of(Rep{}, bodies[body].v, local);
}

}  // namespace

double point_speed(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd, int body,
                   const Vec3& local) {
  const char* who = "point_speed";
  detail::check_data(who, model, data);
  detail::check_size(who, "q", q.size(), "model.nq", model.nq);
  detail::check_size(who, "qd", qd.size(), "model.nv", model.nv);
  if (body < 0 || body >= model.nv) detail::throw_size(who, "body", body, "below model.nv", model.nv);
  return model.planar ? speed_pass<PlanarRep>(model, data, q, qd, body, local)
                      : speed_pass<SpatialRep>(model, data, q, qd, body, local);
}

}  // namespace whip
