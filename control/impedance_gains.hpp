// The gains K, B of the joint-space impedance law (eq. 7.1 / 8.1, control/impedance.hpp).
#pragma once
#include <Eigen/Core>

namespace whip {

// The wrist's flexion-extension stiffness [N m/rad] of the planar-wrist arm
// (docs/wrist.md: the smaller of the two directions of the human wrist's
// measured passive stiffness; flexion-extension is the less stiff one).
constexpr double wrist_stiffness = 1.21;

struct ImpedanceGains {
  Eigen::MatrixXd K, B;
  static ImpedanceGains planar();   // eq. 7.2, B = 0.1 K
  static ImpedanceGains spatial();  // eq. 8.2, B = 0.05 K
  // eq. 7.2 and the wrist: K = [[K_7.2, 0], [0, k_w]], B = 0.1 K (no coupling given, so none).
  static ImpedanceGains planar_wrist(double k_wrist = wrist_stiffness);
  void validate(int arm_dof) const;
};

}  // namespace whip
