#include "core/data.hpp"

#include "core/size_budget.hpp"

namespace whip {

const char* to_string(Stage stage) {
  switch (stage) {
    case Stage::position: return "position";
    case Stage::velocity: return "velocity";
    default: return "none";
  }
}

Data::Data(const Model& model) : nv(model.nv) {
  check_memory(model.nv, model.nv, sizeof(double), "the mass matrix (CRBA)");  // the largest array: checked first
  const auto n = static_cast<std::size_t>(model.nv);
  X.resize(n);
  world_rotation.assign(n, Mat3::Identity());
  world_position.assign(n, Vec3::Zero());
  v.assign(n, Motion::Zero());
  if (model.planar)
    body3.resize(n);
  else
    body6.resize(n);
  general_rotation.assign(model.planar ? 0 : static_cast<std::size_t>(model.general_joints), Mat3::Identity());
  direction.resize(static_cast<std::size_t>(model.direction_nodes));
  ball.resize(static_cast<std::size_t>(model.ball_joints));
  D = Eigen::VectorXd::Zero(model.nv);
  u = Eigen::VectorXd::Zero(model.nv);
  qdd = Eigen::VectorXd::Zero(model.nv);
  tau = Eigen::VectorXd::Zero(model.nv);
  M = Eigen::MatrixXd::Zero(model.nv, model.nv);
  zeros = Eigen::VectorXd::Zero(model.nv);
}

}  // namespace whip
