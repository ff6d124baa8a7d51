#include "optimize/tip_speed.hpp"

#include "core/error.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/point_speed.hpp"

namespace whip {

Vec3 tip_velocity(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& qd) {
  forward_kinematics(model, data, q);
  body_velocities(model, data, qd);
  const Motion& v = data.v[static_cast<std::size_t>(model.tip_body)];  // [omega; v_origin], body frame
  const Vec3 local = v.tail<3>() + v.head<3>().cross(model.tip_offset);
  return data.world_rotation[static_cast<std::size_t>(model.tip_body)] * local;
}

TipSpeedMaximum::TipSpeedMaximum(const Model& model, double h) : model_(model), h_(h), data_(model) {}

void TipSpeedMaximum::observe(long k, const Integrator& state) {
  const double s = point_speed(model_, data_, state.q(), state.qd(), model_.tip_body, model_.tip_offset);
  if (k == 0 || s > speed_max) {
    speed_max = s;
    t_max = static_cast<double>(k) * h_;
  }
}

}  // namespace whip
