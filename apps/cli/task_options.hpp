// Options shared by the whip-task subcommands (evaluate, optimize, landscape,
// compare-optimizers, crosscheck):
//   --task planar|spatial [model options] [integrator options]
//   [--target X,Y,Z | --target-index 1..6] [--duration T] [--t0 S]
//   [--movement single|two|oscillation] [--stiffness-matrix thesis|symmetric]
// The model defaults to the fitted whip held by the task's arm. The task
// itself is assembled by apps/studies/task_study.hpp.
#pragma once
#include <string>

#include "apps/cli/flag_names.hpp"
#include "apps/cli/integrator_options.hpp"
#include "apps/cli/model_options.hpp"
#include "apps/studies/task_study.hpp"

namespace CLI {
class App;
}

namespace whip::cli {

struct TaskCliOptions {
  std::string task = "planar";
  ModelOptions model;
  IntegratorCliOptions integrator;
  std::string target;  // X,Y,Z
  int target_index = 1;
  bool target_index_given = false;  // --target-index was on the command line
  double duration = 3.0;
  double activation_time = 0.1;
  std::string movement = "single";  // single | two | oscillation (optimize/movement.hpp)
  std::string objective = "L-star";  // L-star | tip-speed | hit (optimize/tip_speed.hpp, optimize/hit.hpp)
  std::string stiffness_matrix = "thesis";  // thesis | symmetric (optimize/whip_task.hpp)
  std::string accuracy = "thesis";  // thesis | converged (optimize/task_accuracy.hpp)
  std::string contacts = "off";     // on | off (docs/contacts.md)
};

void add_task_options(CLI::App& app, TaskCliOptions& options);
// --objective L-star|tip-speed|hit (evaluate, optimize).
void add_objective_option(CLI::App& app, TaskCliOptions& options);
// --accuracy thesis|converged (evaluate, optimize).
void add_accuracy_option(CLI::App& app, TaskCliOptions& options);

// The model options resolved for the task: the fitted whip by default, the
// task's arm (an --arm of another kind is an error).
ModelConfig resolve_task_model(const TaskCliOptions& options);
// The study's set-up options the command line describes.
studies::TaskSetupOptions task_setup_options(const TaskCliOptions& options);
// The model and the task built from the options (the task refers to *model).
using ResolvedTask = studies::TaskSetup;
ResolvedTask resolve_task(const TaskCliOptions& options);
// `base` (its integrator and timing options) with the task, preset and target
// replaced: the set-up of a thesis optimum (optimize/thesis_data.hpp).
ResolvedTask resolve_preset_task(const TaskCliOptions& base, const std::string& task, const std::string& preset,
                                 int target);
// The task's quantities and their options, for with_flags().
const FlagNames& task_flag_names();

}  // namespace whip::cli
