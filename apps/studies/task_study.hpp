// The whip task (thesis ch. 7, 8) as library calls: its set-up (model, gains by
// kind, default target), one evaluation (optionally with the trajectory CSV),
// and one optimisation with its evaluation log (apps/studies/evaluation_log.hpp).
//
//   studies::TaskSetupOptions o;             // planar, the fitted whip, T = 3 s, t0 = 0.1 s
//   o.model = studies::fitted_task_model(o.kind);
//   const studies::TaskSetup s = studies::make_task(o);
//   const studies::TaskRun run = studies::evaluate_task(*s.task, params);
#pragma once
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/presets.hpp"
#include "core/io/provenance.hpp"
#include "optimize/optimizer.hpp"
#include "optimize/robust_objective.hpp"
#include "optimize/whip_task.hpp"

namespace whip::studies {

struct TaskSetupOptions {
  TaskKind kind = TaskKind::planar;
  ModelConfig model;             // must carry the task's arm (fitted_task_model(kind) is the default whip)
  IntegratorOptions integrator;  // semi-implicit Euler, h = 1e-4
  std::optional<Vec3> target;    // default: the model file's target (MJCF), else default_target(model, kind, target_index)
  int target_index = 1;          // spatial: table 8.2's target 1, 2 or 3; the authors' 4, 5 or 6
  double duration = 3.0;         // T [s]
  double activation_time = 0.1;  // t0 [s]: only gravity compensation acts before it
  MovementFamily movement = MovementFamily::single;  // optimize/movement.hpp
  double gains_scale = 1.0;      // the arm's impedance K and B scaled together (the impedance-matching study)
  // K and B scaled apart, on top of gains_scale (the sweep's stiffness_scale
  // with its damping rule: B by c, or by sqrt(c) for a constant damping ratio).
  double stiffness_scale = 1.0;
  double damping_scale = 1.0;
  TaskObjectiveKind objective = TaskObjectiveKind::L_star;  // optimize/tip_speed.hpp
  // eq. 8.2's K and B as printed, or their symmetric parts (optimize/whip_task.hpp).
  StiffnessMatrix stiffness_matrix = StiffnessMatrix::thesis;
  bool track_tip_speed = false;  // measure the peak tip speed with the L* objective too
  // thesis, or converged: L* in continuous time on RK4 at the model's converged step (optimize/task_accuracy.hpp).
  TaskAccuracy accuracy = TaskAccuracy::thesis;
  bool contacts = false;   // issue 39: MuJoCo's soft contacts (core/io/mjcf_contacts.hpp task_contact_model)
  std::string model_file;  // the contacts' geometry: an MJCF file's own (empty: the preset's)
};

// A preset whip (core/presets.hpp) held by the task's arm: planar, or made
// spatial with node spheres of the default radius (as `--whip NAME --arm KIND`).
ModelConfig preset_task_model(const std::string& preset, TaskKind kind);
// The fitted whip (table 6.1) held by the task's arm: the default model.
ModelConfig fitted_task_model(TaskKind kind);

// The model and the task built from the options (the task refers to *model).
struct TaskSetup {
  std::unique_ptr<Model> model;
  std::unique_ptr<WhipTask> task;
  std::string model_description;
};
// Throws InputError for a duration or t0 that is not finite and positive
// ("duration 0: expected ...", "activation time -1: ...") or a bad target index.
TaskSetup make_task(const TaskSetupOptions& options);
// `base` (its integrator and timing) with the task, preset and target index
// replaced: the set-up of a thesis optimum (optimize/thesis_data.hpp).
TaskSetup make_preset_task(TaskSetupOptions base, TaskKind kind, const std::string& preset, int target_index);

// One evaluation, timed. With `trajectory_csv`, the trajectory is written there
// at `trajectory_rate` Hz: t, theta_j, phi_j, tau_j, elbow, hand, node k, tip,
// (x, y, z each; the shoulder is at the origin), the tip's velocity
// tip_vx, tip_vy, tip_vz at full precision, the target, then every joint angle
// q_1..q_nv at full precision (the whole state replays). The file is committed
// only when the evaluation succeeds.
struct TaskRun {
  TaskEvaluation evaluation;
  double wall_s = 0.0;
};
// The trajectory's default sample rate [Hz].
inline constexpr double default_trajectory_rate = 100.0;

TaskRun evaluate_task(const WhipTask& task, const Eigen::VectorXd& params, const std::string& trajectory_csv = {},
                      double trajectory_rate = default_trajectory_rate);
// The same trajectory as numbers (what the Python module returns): the CSV's
// columns and, row-major, one row of them per sample; the rows up to the
// failure when the evaluation fails.
struct TaskTrajectory {
  std::vector<std::string> columns;
  std::vector<double> values;  // rows x columns.size()
  long rows = 0;
};
TaskRun evaluate_task(const WhipTask& task, const Eigen::VectorXd& params, TaskTrajectory& trajectory,
                      double trajectory_rate = default_trajectory_rate);

// One optimisation of the task's parameters within its movement family's
// bounds (tables 7.2, 8.1, data/movements/bounds.json), from `x0` (empty: the
// midpoint of the bounds), optionally polished by a local method from the best
// distinct global points. With `out_dir`, every evaluation is appended to
// out_dir/evaluations.csv with its phase and flushed as it completes, and the
// optimum goes to out_dir/best.json; both carry the provenance.
// `progress(index, best L so far)` is called after each evaluation.
struct TaskOptimizationOptions {
  OptimizerOptions optimizer;
  PolishOptions polish;  // algorithm empty: no polish
  Eigen::VectorXd x0;    // empty: the midpoint of the bounds
  std::string out_dir;   // empty: no files
  // An out_dir that holds an evaluation log is refused unless one of these is set.
  // resume: replay the log (the optimisers are deterministic: the k-th point
  // asked for must equal the k-th logged one, bitwise) and simulate only the
  // evaluations after it; the budget may be larger than the logged run's.
  // force: start afresh, overwriting the log.
  bool resume = false;
  bool force = false;
  // The robust objective (optimize/robust_objective.hpp) in place of the
  // task's own value: the optimiser minimises the statistic over the draws.
  std::optional<RobustOptions> robust;
  // Another engine's evaluation of the task's movements, e.g. MuJoCo on a
  // model file as it is (apps/mujoco/mj_task.hpp); empty: this engine. Its
  // settings text joins the log's, so a resume checks it.
  struct Engine {
    std::string settings;
    std::function<TaskEvaluation(const Eigen::VectorXd&)> evaluate;  // must be safe on several threads
  };
  std::optional<Engine> engine;
  // The batch algorithms' (optimize/batch_search.hpp) worker threads (0: all
  // cores), or with a robust objective and one of NLopt's algorithms the
  // draws' threads (a batch algorithm's draws run on its point's thread); the
  // result does not depend on them. NLopt's algorithms otherwise take 1 only.
  int threads = 1;
  int budget() const;    // the global plus the local evaluation budget
};
// The threads an optimisation uses: 1 for NLopt's algorithms (InputError when
// more are asked for), else `threads` clamped to the population (worker_threads).
int optimization_threads(const TaskOptimizationOptions& options, int parameter_count);
struct TaskOptimization {
  PolishedResult result;  // result.global: the global run; best_* over both phases
  TaskEvaluation best;    // the task evaluated at result.best_params (by the engine, if one is given)
  std::optional<RobustEvaluation> robust;  // with a robust objective: its draws at result.best_params
  int failed = 0;         // evaluations that failed (penalty failed_evaluation_penalty)
  Provenance provenance;  // of the task and the optimiser's settings
  int replayed = 0;       // evaluations served from a resumed log
  int simulated = 0;      // evaluations simulated in this run
  int threads = 1;        // the threads that evaluated the batches (optimization_threads)
};
TaskOptimization optimize_task(const WhipTask& task, const TaskOptimizationOptions& options,
                               const std::function<void(int index, double best)>& progress = {});

}  // namespace whip::studies
