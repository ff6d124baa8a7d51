#include "integrators/lagrangian.hpp"

#include "dynamics/energy.hpp"

namespace whip {

Vec3 relative_linear_momentum(const Model& model, Data& data, const VectorRef& q, const VectorRef& qd) {
  forward_kinematics(model, data, q);
  body_velocities(model, data, qd);
  return stage_linear_momentum(model, data, data.state);
}

}  // namespace whip
