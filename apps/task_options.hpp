// Options shared by the whip-task subcommands (evaluate, optimize):
//   --task planar|spatial [model options] [integrator options]
//   [--target X,Y,Z | --target-index 1|2|3] [--duration T] [--t0 S]
//   [--movement single|two|oscillation]
// The model defaults to the fitted whip held by the task's arm.
#pragma once
#include <memory>
#include <optional>
#include <string>

#include "apps/integrator_options.hpp"
#include "apps/model_options.hpp"
#include "optimize/whip_task.hpp"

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
  double duration = 3.0;
  double activation_time = 0.1;
  std::string movement = "single";  // single | two | oscillation (optimize/movement.hpp)
};

void add_task_options(CLI::App& app, TaskCliOptions& options);

// The model and the task built from the options (the task refers to *model).
struct ResolvedTask {
  std::unique_ptr<Model> model;
  std::unique_ptr<WhipTask> task;
  std::string model_description;
};
ResolvedTask resolve_task(const TaskCliOptions& options);
// `base` (its integrator and timing options) with the task, preset and target
// replaced: the set-up of a thesis optimum (optimize/thesis_data.hpp).
ResolvedTask resolve_preset_task(TaskCliOptions base, const std::string& task, const std::string& preset, int target);

}  // namespace whip::cli
