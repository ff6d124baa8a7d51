// Movement families of the whip task (--movement single|two|oscillation): the
// parameter vector of each, its names and bounds (data/movements/bounds.json,
// in the manner of tables 7.2 and 8.1), and the zero-torque trajectory it
// describes (control/min_jerk.hpp, control/windowed_oscillation.hpp).
//   single      phi_i, phi_f, D                 one submovement (eq. 7.5), the thesis's
//   two         phi_i, phi_m, phi_f, D1, b2_frac, D2_extra
//               eq. 2.2 with m = 2: phi_i + Delta1 s((t - t0)/D1) + Delta2 s((t - t0 - b2)/D2),
//               Delta1 = phi_m - phi_i, Delta2 = phi_f - phi_m, b2 = b2_frac D1,
//               D2 = D1 - b2 + D2_extra (the second ends D2_extra after the first)
//   oscillation phi_i, phi_f, D, A (per joint), f, psi
//               single + A w(u) sin(2 pi f (t - t0) + psi), w(u) = sin^2(pi u), u = (t - t0)/D
// Every family starts with phi_i, so the initial posture is params.head(arm_dof).
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/min_jerk.hpp"

namespace whip {

enum class TaskKind { planar, spatial };
enum class MovementFamily { single, two, oscillation };

MovementFamily parse_movement_family(const std::string& name);
const char* to_string(MovementFamily family);
std::vector<std::string> movement_family_names();

namespace detail {
struct EmbeddedMovementFile {
  const char* name;  // file name without .json: "bounds", "best_known"
  const char* json;
};
const std::vector<EmbeddedMovementFile>& embedded_movement_files();
}  // namespace detail
// The JSON text of data/movements/<name>.json; InputError for an unknown name.
std::string movement_data(const std::string& name);

struct MovementSpace {
  TaskKind kind;
  MovementFamily family;
  std::vector<std::string> names;
  Eigen::VectorXd lower, upper;              // the optimiser's box
  Eigen::VectorXd joint_lower, joint_upper;  // every posture of a movement must stay inside
  int arm_dof() const { return static_cast<int>(joint_lower.size()); }
  int size() const { return static_cast<int>(names.size()); }

  // Throws InputError naming the problem (size, non-finite, durations <= 0).
  void check(const Eigen::VectorXd& params) const;
  // The zero-torque trajectory of params, the movement starting at t0.
  ZeroTorqueTrajectory trajectory(const Eigen::VectorXd& params, double t0) const;
  // When the last submovement or window ends.
  double end_time(const Eigen::VectorXd& params, double t0) const;
};

// Read from data/movements/bounds.json (embedded at build time): its "planar",
// "spatial" or, for the planar task with a 3-DOF arm (arm_dof 3, the
// planar-wrist arm), "planar_wrist" section; arm_dof 0 is the kind's thesis arm.
MovementSpace movement_space(TaskKind kind, MovementFamily family, int arm_dof = 0);

// A planar single movement (phi_1i, phi_2i, phi_1f, phi_2f, D) for the
// planar-wrist arm: the wrist's phi_3i = wrist_i, phi_3f = wrist_f (default
// straight), i.e. (phi_1i, phi_2i, wrist_i, phi_1f, phi_2f, wrist_f, D).
Eigen::VectorXd with_wrist(const Eigen::VectorXd& planar_single, double wrist_i = 0.0, double wrist_f = 0.0);

// The largest excursion of trajectory's posture beyond [lower, upper] over
// [t_begin, t_end], sampled every `dt` and at both ends (0 when inside).
double joint_range_violation(const ZeroTorqueTrajectory& trajectory, const Eigen::VectorXd& lower,
                             const Eigen::VectorXd& upper, double t_begin, double t_end, double dt);

}  // namespace whip
