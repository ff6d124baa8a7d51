// What `whip optimize` minimises, beyond --objective: the robust objective
// (--robust mean|worst over motor-noise draws, optimize/robust_objective.hpp)
// and the engine (--engine mujoco: MuJoCo on the --model file as it is).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "apps/cli/task_options.hpp"

namespace CLI {
class App;
}

namespace whip::cli {

struct ObjectiveCliOptions {
  std::string engine = "ours";
  std::string robust;  // empty: the task's own value
  std::optional<int> draws;
  std::optional<double> noise, noise_duration;
  std::optional<std::uint64_t> seed;
};
void add_optimize_objective_options(CLI::App& app, ObjectiveCliOptions& options);
// Before the task is resolved: the model options the engine implies.
void prepare_task_options(const ObjectiveCliOptions& options, TaskCliOptions& task);
// Sets study.robust and study.engine; InputError for a --robust-* option
// without --robust, or an engine that cannot run the task.
void apply_optimize_objective(const ObjectiveCliOptions& options, const TaskCliOptions& task, const ResolvedTask& r,
                              studies::TaskOptimizationOptions& study);

}  // namespace whip::cli
