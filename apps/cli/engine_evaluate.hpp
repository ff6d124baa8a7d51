// `whip evaluate|optimize --engine mujoco --model FILE.xml`: the task run by
// MuJoCo on the model file as it is, contacts included (apps/mujoco/mj_task.hpp).
#pragma once
#include <string>

#include "apps/cli/named_params.hpp"
#include "apps/cli/task_options.hpp"

namespace CLI {
class App;
}

namespace whip::cli {

// --engine ours|mujoco (evaluate, optimize).
void add_engine_option(CLI::App& app, std::string& engine);

// "ours" | "mujoco"; InputError otherwise, and for mujoco without a plain
// MJCF --model, with model overrides, with --accuracy converged, or in a build without MuJoCo.
bool mujoco_engine(const std::string& engine, const TaskCliOptions& task);
// The optimiser's engine for it (`whip optimize --engine mujoco`); the task must outlive it.
studies::TaskOptimizationOptions::Engine mujoco_task_engine(const TaskCliOptions& options, const ResolvedTask& r);
// Runs it and prints the text report or, with `json`, one JSON object.
void run_mujoco_evaluate(const TaskCliOptions& options, const ResolvedTask& r, const TaskParams& params, bool json);

}  // namespace whip::cli
