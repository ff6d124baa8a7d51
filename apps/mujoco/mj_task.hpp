// The whip task run by MuJoCo 2.2 on a model file as it is (issue 34, `whip
// evaluate --engine mujoco`): the file's own timestep and its contacts (the
// authors' files: collision="all", MuJoCo's default contact parameters, Euler
// at 1e-4: the setting the thesis's numbers come from). Our controller
// (eq. 7.1 / 8.1, gravity compensation from the imported model) gives the
// torques from MuJoCo's state at each step, as in the cross-check.
#pragma once
#include <functional>

#include <Eigen/Core>

#include "apps/mujoco/mj_run.hpp"
#include "apps/mujoco/mj_whip.hpp"
#include "optimize/whip_task.hpp"

namespace whip::mujoco {

// L* over MuJoCo's states k = 0..steps (the thesis's definition: the state
// after step k has time k h). `each(k, tip)` (optional) sees every state's tip.
struct StepMinimum {
  double L_star = 0.0, t_star = 0.0;
  int contacts_max = 0;  // the most contacts MuJoCo found at any step
};
StepMinimum run_step_minimum(MujocoRun& run, const Vec3& target, long steps, double h,
                             const std::function<void(long, const Vec3&)>& each = {});

struct FileTaskEvaluation {
  double L_star = 0.0, t_star = 0.0;
  double h = 0.0;  // the file's timestep
  long steps = 0;
  bool contacts = true;
  int contacts_max = 0;
};
// The task (its controller, initial state, duration and target) on `file`
// with MuJoCo, contacts as the file has them unless `contacts` is false.
// Throws NumericalError when MuJoCo flags a bad state.
FileTaskEvaluation evaluate_on_file(const WhipTask& task, const Eigen::VectorXd& params, const MjcfFile& file,
                                    bool contacts = true);

// The same as the optimiser's engine (studies::TaskOptimizationOptions::Engine):
// a failure MuJoCo flags is a failed evaluation (ok false, its message), the
// step minimum is both L* and L*c (MuJoCo gives no states between steps), and
// the settings name MuJoCo's version and the file's content hash. Each call
// loads the file afresh, so calls on several threads share nothing.
TaskEvaluation file_task_evaluation(const WhipTask& task, const Eigen::VectorXd& params, const MjcfFile& file);
std::string file_engine_settings(const MjcfFile& file);

}  // namespace whip::mujoco
