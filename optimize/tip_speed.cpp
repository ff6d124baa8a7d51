#include "optimize/tip_speed.hpp"

#include "core/error.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

Vec3 tip_velocity(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qd) {
  forward_kinematics(model, data, q);
  body_velocities(model, data, qd);
  const Motion& v = data.v[static_cast<std::size_t>(model.tip_body)];  // [omega; v_origin], body frame
  const Vec3 local = v.tail<3>() + v.head<3>().cross(model.tip_offset);
  return data.world_rotation[static_cast<std::size_t>(model.tip_body)] * local;
}

TipSpeedMaximum::TipSpeedMaximum(const Model& model, double h)
    : model_(model), h_(h), data_(model), J_(PointJacobian::Zero(3, model.nv)) {}

void TipSpeedMaximum::observe(long k, const Integrator& state) {
  forward_kinematics(model_, data_, state.q());
  point_jacobian(model_, data_, model_.tip_body, model_.tip_offset, J_);
  v_.noalias() = J_ * state.qd();
  const double s = v_.norm();
  if (k == 0 || s > speed_max) {
    speed_max = s;
    t_max = static_cast<double>(k) * h_;
  }
}

}  // namespace whip
