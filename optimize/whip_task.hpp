// The whip-targeting task (thesis ch. 7, 8), as the authors' implementation runs
// it: arm at phi_i at rest, the whip hanging straight down in the world, tau_G
// only before t0, then one minimum-jerk movement over D (or another movement
// family, optimize/movement.hpp); L* is the minimum over all steps of the
// tip-to-target distance (state after step k has time k h).
#pragma once
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "control/impedance.hpp"
#include "core/constants.hpp"
#include "core/model.hpp"
#include "integrators/integrator.hpp"
#include "optimize/authors_data.hpp"
#include "optimize/movement.hpp"
#include "optimize/task_accuracy.hpp"
#include "optimize/task_minimum.hpp"
#include "optimize/tip_speed.hpp"

namespace whip {

TaskKind parse_task_kind(const std::string& name);
const char* to_string(TaskKind kind);

// The single movement's parameters: phi_i (one per arm joint), phi_f, D:
// planar (phi_1i, phi_2i, phi_1f, phi_2f, D), planar-wrist 7, spatial 9.
// `arm_dof` 0 means the kind's thesis arm (2 planar, 4 spatial); 3 is the
// planar-wrist arm (planar task). WhipTask::space() has those of any family.
int task_parameter_count(TaskKind kind, int arm_dof = 0);
// Table 7.2 (planar), table 7.2 with the wrist's phi_3i, phi_3f in
// [-wrist_range, wrist_range] (planar-wrist), table 8.1 (spatial).
void task_bounds(TaskKind kind, Eigen::VectorXd& lower, Eigen::VectorXd& upper, int arm_dof = 0);
std::vector<std::string> task_parameter_names(TaskKind kind, int arm_dof = 0);
// The wrist's movement range [rad] either side of straight (docs/wrist.md): within
// the human wrist's active flexion (about 80 deg) and extension (about 70 deg).
constexpr double wrist_range = pi / 3;

// Target: (full reach + 0.01, 0, 0) planar; spatial index 1, 2, 3 is
// (R, azimuth, elevation) = (R, 0, 0), (R, 45 deg, 0), (R, 45 deg, 45 deg), R = full reach + 0.01;
// 4, 5, 6 are the authors' later targets at the same angles at full reach, as
// their files print them (optimize/authors_data.hpp; fixed points, whatever the model).
Vec3 default_target(const Model& model, TaskKind kind, int target_index = 1);
// The arm's limbs (upper arm + forearm, + hand with the wrist) + whip length:
// the farthest the tip can be from the shoulder, the links being rigid. A
// default target sits 0.01 m beyond it, so L* >= |target| - full_reach =
// 0.010 m (the physical floor), for any arm.
double full_reach(const Model& model);

// Finite objective value given to an evaluation that diverged (see docs).
constexpr double failed_evaluation_penalty = 10.0;

struct TaskOptions {
  double activation_time = 0.1;  // t0
  double duration = 3.0;         // T
  IntegratorOptions integrator;  // semi-implicit Euler at 1e-4 by default
  Vec3 target = Vec3::Zero();
  ImpedanceGains gains;
  MovementFamily movement = MovementFamily::single;
  // What task_objective() returns: L*, or -tip_speed_max (optimize/tip_speed.hpp).
  TaskObjectiveKind objective = TaskObjectiveKind::L_star;
  // Measure the peak tip speed (one Jacobian a step) even when the objective is
  // L*; it is always measured for the tip-speed objective.
  bool track_tip_speed = false;
  bool measures_tip_speed() const { return track_tip_speed || objective == TaskObjectiveKind::tip_speed; }
  // The hit objective's criterion (optimize/hit.hpp), measured only for it.
  HitCriterion hit = authors_hit_criterion();
  bool measures_hit() const { return objective == TaskObjectiveKind::hit; }
  // thesis: L* the minimum over the steps of `integrator` (the thesis's task);
  // converged: L* the closest approach in continuous time on the scheme and
  // step of converged_integrator(model) (RK4, or the IMEX scheme where the
  // dampers are stiff; optimize/task_accuracy.hpp): WhipTask replaces the
  // integrator's kind and step, keeping its divergence policy. Hinge models only.
  TaskAccuracy accuracy = TaskAccuracy::thesis;
  std::shared_ptr<const ContactModel> contacts;  // null: no contacts (issue 39, docs/contacts.md)
};

// A task evaluation. A failed one (ok false) scores failed_evaluation_penalty:
// the run diverged under the divergence policy (integrators/run_loop.hpp), or the
// movement or its initial posture is infeasible; `cause` and `failure_time` say
// which and when.
struct TaskEvaluation {
  bool ok = true;
  std::string message;  // why it failed
  std::string cause;    // the run's NumericalFailure cause, "initial posture" or "joint range"
  double failure_time = -1.0;
  // The step minimum (thesis accuracy) or the closest approach in continuous
  // time (converged accuracy, optimize/closest_approach.hpp).
  double L_star = failed_evaluation_penalty;
  double t_star = 0.0;
  // The closest approach between steps: the cubic through the tip positions of
  // the four steps around each interval next to the step minimum, minimised
  // over the interval (<= L_star). Reported only; optimisers use L_star. With
  // converged accuracy it is L_star itself.
  double L_star_continuous = failed_evaluation_penalty;
  double t_star_continuous = 0.0;
  Vec3 tip_at_min = Vec3::Zero();
  long steps = 0;
  // The largest tip speed over the steps and its time, when the options
  // measure it (TaskOptions::measures_tip_speed); 0 for a failed evaluation.
  bool tip_speed_measured = false;
  double tip_speed_max = 0.0, t_tip_speed_max = 0.0;
  // The hit objective's measure (TaskOptions::measures_hit): the smallest
  // distance of the last nodes to the target, its time and node (1-based), and
  // whether it is within the criterion's radius; a failed evaluation never hits.
  bool hit_measured = false, hit = false;
  double hit_distance = failed_evaluation_penalty, t_hit_distance = 0.0;
  int hit_node = 0;
  // What the optimiser minimises (TaskOptions::objective): L_star,
  // -tip_speed_max, or hit_distance (0 on a hit); failed_evaluation_penalty when failed.
  double objective = failed_evaluation_penalty;
};

// The inputs WhipTask::evaluate applies at `params`: the arm's controller, the
// torque callback that calls it and the movement's breakpoints; and the initial
// state. Built in one place, for the evaluation, the timing harness and the
// MuJoCo comparison.
struct TaskInputs {
  std::unique_ptr<ImpedanceController> controller;  // inputs.torque calls it
  Inputs inputs;
  Eigen::VectorXd q0;  // size nq; qd0 = 0
};

// Which K (and B) the controller uses: eq. 8.2's as printed (the thesis's,
// not symmetric), or its symmetric part (K + K^T) / 2, with B's likewise, as
// the authors' later code has it (their modules/constants.py K_4DOF). The
// planar gains (eq. 7.2) are symmetric already.
enum class StiffnessMatrix { thesis, symmetric };
// "thesis" | "symmetric"; InputError otherwise.
StiffnessMatrix parse_stiffness_matrix(const std::string& name);
const char* to_string(StiffnessMatrix kind);
// The gains with K and B replaced by their symmetric parts.
ImpedanceGains symmetric_gains(ImpedanceGains gains);

// The impedance gains of the task's arm: eq. 7.2 (planar, B = 0.1 K), eq. 7.2
// with the wrist (planar-wrist, arm_dof 3: ImpedanceGains::planar_wrist) or
// eq. 8.2 (spatial, B = 0.05 K).
ImpedanceGains task_gains(TaskKind kind, int arm_dof = 0);
// Complete options for a task of `kind` on `model` (which carries the kind's
// arm): the kind's gains, default_target(model, kind, target_index), T = 3 s,
// t0 = 0.1 s, semi-implicit Euler at h = 1e-4, the single movement. What
// `TaskOptions{}` lacks (gains of the arm's size, a target) is filled in:
//   const WhipTask task(model, TaskKind::planar, make_task_options(model, TaskKind::planar));
TaskOptions make_task_options(const Model& model, TaskKind kind, int target_index = 1);

class WhipTask {
 public:
  // The model must carry an arm of the kind's shape; options.gains of the arm's size.
  WhipTask(const Model& model, TaskKind kind, TaskOptions options);

  // Thread-safe: each call has its own integrator and workspace. `sample`, when
  // given, is called every `sample_every` steps (and at step 0).
  TaskEvaluation evaluate(const Eigen::VectorXd& params, const TaskSampleFn& sample = {}, int sample_every = 1) const;
  // Arm at phi_i, whip straight down in the world, at rest. Spatial: the handle
  // pair (alpha, beta) with beta in (-pi/2, pi/2). Returns false, the reason in
  // `why`, when the straight-down handle is at the two-hinge singularity
  // (beta = +-pi/2); evaluate() then returns a failed evaluation naming it.
  bool try_initial_state(const Eigen::VectorXd& phi_i, Eigen::VectorXd& q0, std::string& why) const;
  // The same; throws InputError at the singular pose.
  void initial_state(const Eigen::VectorXd& phi_i, Eigen::VectorXd& q0) const;
  void check_parameters(const Eigen::VectorXd& params) const;
  // The arm's controller for `params` (eq. 7.1 / 8.1): what evaluate() applies.
  ImpedanceController controller(const Eigen::VectorXd& params) const;
  // The controller, inputs and initial state at `params`; InputError at a singular posture.
  TaskInputs inputs(const Eigen::VectorXd& params) const;

  const Model& model() const { return *model_; }
  TaskKind kind() const { return kind_; }
  const TaskOptions& options() const { return options_; }
  // The movement family's parameters, names and bounds.
  const MovementSpace& space() const { return space_; }
  int parameter_count() const { return space_.size(); }
  const std::vector<std::string>& parameter_names() const { return space_.names; }

 private:
  const Model* model_;
  TaskKind kind_;
  TaskOptions options_;
  MovementSpace space_;
  Eigen::VectorXd reach_;  // tip reach per joint (point_reach)
  TaskInputs controlled_inputs(const Eigen::VectorXd& params) const;  // without q0
};

}  // namespace whip
