// Gravity compensation of the arm (eq. 7.3, 7.4):
//   tau_G = J1^T (-M1 g) + J2^T (-M2 g) + J3^T (-m_w g)
// at the upper-arm COM, the forearm COM and the hand, with the whole whip mass
// m_w = N m at the hand. The planar-wrist arm adds its hand's COM, and the
// whip mass sits at the handle (the hand's end).
#pragma once
#include <array>

#include "core/data.hpp"
#include "core/model.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

class GravityCompensation {
 public:
  explicit GravityCompensation(const Model& model);  // requires an arm
  // Writes the arm_dof compensation torques; uses data's kinematics buffers.
  void compute(const Model& model, Data& data, const VectorRef& q, Eigen::Ref<Eigen::VectorXd> tau_arm) const;

 private:
  struct Load {
    int body;
    Vec3 local;
    double mass;
  };
  std::array<Load, 4> loads_{};  // each arm body's COM, then the whip mass at the handle
  std::size_t loads_count_ = 0;
  int arm_dof_ = 0;
};

}  // namespace whip
