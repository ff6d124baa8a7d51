#include "core/data.hpp"

namespace whip {

Data::Data(const Model& model) {
  const auto n = static_cast<std::size_t>(model.nv);
  X.resize(n);
  world_rotation.assign(n, Mat3::Identity());
  world_position.assign(n, Vec3::Zero());
  v.assign(n, Motion::Zero());
  a.assign(n, Motion::Zero());
  c.assign(n, Motion::Zero());
  f.assign(n, Force::Zero());
  IA.assign(n, Mat6::Zero());
  pA.assign(n, Force::Zero());
  U.assign(n, Vec6::Zero());
  D = Eigen::VectorXd::Zero(model.nv);
  u = Eigen::VectorXd::Zero(model.nv);
  aba6.resize(n);
  X2.resize(n);
  aba2.resize(n);
  IA2.assign(n, Eigen::Matrix3d::Zero());
  v2.assign(n, Eigen::Vector3d::Zero());
  a2.assign(n, Eigen::Vector3d::Zero());
  c2.assign(n, Eigen::Vector3d::Zero());
  pA2.assign(n, Eigen::Vector3d::Zero());
  U2.assign(n, Eigen::Vector3d::Zero());
  qdd = Eigen::VectorXd::Zero(model.nv);
  tau = Eigen::VectorXd::Zero(model.nv);
  M = Eigen::MatrixXd::Zero(model.nv, model.nv);
  zeros = Eigen::VectorXd::Zero(model.nv);
}

}  // namespace whip
