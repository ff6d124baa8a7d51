// The wrist (thesis section 9.2, docs/wrist.md): the planar-wrist arm's task
// models, the locked-wrist limit, and how much of the hand's speed at t* the
// wrist supplies.
//
//   const studies::HandSpeedShare s = studies::hand_speed_share(task, params);
//   // s.share[2]: the wrist's part of the handle's speed at t*
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "apps/studies/task_study.hpp"
#include "core/presets.hpp"

namespace whip::studies {

// A preset whip held by the planar-wrist arm with hand `arm` (default: de Leva's hand, core/builders.hpp).
ModelConfig wrist_task_model(const std::string& preset, const ArmSpec& arm = ArmSpec{});
// The 2-joint arm whose forearm carries `arm`'s hand welded on straight (the
// wrist locked at 0): forearm length + hand length, the two bodies' mass, COM
// and inertia combined (parallel axes). For a hand of zero length, mass and
// inertia it is table 3.1's arm itself.
ArmSpec welded_hand(const ArmSpec& arm);

// The handle's velocity at the task's t* and each arm joint's part of it:
// v = sum_j v_j with v_j = (axis_j x (p - o_j)) qd_j, share_j = v_j . v / |v|^2
// (the shares sum to 1; the wrist's is share[2]).
struct HandSpeedShare {
  TaskEvaluation evaluation;
  double hand_speed = 0.0;               // |v| [m/s]
  std::vector<double> share;             // per arm joint
  std::vector<double> joint_speed;       // |v_j| [m/s]
  Eigen::VectorXd q_arm, qd_arm;         // the arm's angles and rates at t*
};
HandSpeedShare hand_speed_share(const WhipTask& task, const Eigen::VectorXd& params);

// The locked-wrist limit: the wrist arm with `arm`'s hand on `preset`, the
// movement `planar_single` (phi_1i, phi_2i, phi_1f, phi_2f, D) with the wrist
// straight, for each wrist stiffness k (B = 0.1 K as eq. 7.2), against the
// 2-joint arm with the hand welded on (welded_hand) at the same movement.
struct LockedWristRow {
  double stiffness = 0.0;        // k_w [N m/rad]
  double L_star = 0.0;           // the wrist arm's
  double max_wrist_angle = 0.0;  // max |q_wrist| over the run [rad]
  bool ok = true;
  std::string message;
};
struct LockedWrist {
  double L_star_welded = 0.0;  // the 2-joint arm with the hand welded on
  std::vector<LockedWristRow> rows;
};
// `base` gives the integrator, T and t0 (its model and kind are ignored).
LockedWrist locked_wrist(const TaskSetupOptions& base, const std::string& preset, const ArmSpec& arm,
                         const std::vector<double>& stiffness, const Eigen::VectorXd& planar_single);

}  // namespace whip::studies
