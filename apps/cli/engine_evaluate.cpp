#include "apps/cli/engine_evaluate.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/output_flags.hpp"
#include "core/error.hpp"
#include "core/io/model_file.hpp"
#if WHIP_WITH_MUJOCO
#include "apps/mujoco/mj_task.hpp"
#include "optimize/result_json.hpp"
#include "core/io/mjcf_import.hpp"
#endif

namespace whip::cli {

void add_engine_option(CLI::App& app, std::string& engine) {
  app.add_option("--engine", engine, "ours (default) or mujoco: MuJoCo runs the --model MJCF file as it is, "
                 "contacts on (docs/results.md)")->type_name("ours|mujoco");
}

bool mujoco_engine(const std::string& engine, const TaskCliOptions& t) {
  if (engine == "ours") return false;
  if (engine != "mujoco") throw InputError(fmt::format("--engine {}: expected ours or mujoco", engine));
#if !WHIP_WITH_MUJOCO
  throw InputError("--engine mujoco: this build has no MuJoCo (configure with cmake -DWHIP_WITH_MUJOCO=ON)");
#endif
  const ModelOptions& m = t.model;
  if (!m.model_file || !is_mjcf_file(*m.model_file))
    throw InputError("--engine mujoco runs a model file as it is: expected --model FILE.xml (MJCF)");
  if (m.strict)
    throw InputError("--strict with --engine mujoco: expected one of them (MuJoCo runs the file's contacts; --strict "
                     "refuses them)");
  if (t.objective != "L-star")
    throw InputError(fmt::format("--objective {} with --engine mujoco: expected L-star", t.objective));
  if (m.nodes || m.length || m.mass || m.stiffness || m.damping || m.node_radius || m.spatial || m.taper)
    throw InputError("--engine mujoco runs the model file as it is: expected no model overrides with it");
  if (t.accuracy != "thesis")
    throw InputError(fmt::format("--accuracy {} with --engine mujoco: expected thesis (MuJoCo steps the file's "
                                 "own timestep)", t.accuracy));
  return true;
}

#if WHIP_WITH_MUJOCO
namespace {

mujoco::MjcfFile task_file(const TaskCliOptions& o) {
  const std::string& path = *o.model.model_file;
  const MjcfImport in = load_mjcf_file(path, MjcfImportOptions{o.model.arm_joints, false});
  return mujoco::MjcfFile{path, in.joint_names, in.tree.tip_name, in.tree.tip_is_site};
}

}  // namespace

studies::TaskOptimizationOptions::Engine mujoco_task_engine(const TaskCliOptions& o, const ResolvedTask& r) {
  const WhipTask* task = r.task.get();
  const mujoco::MjcfFile file = task_file(o);
  return {mujoco::file_engine_settings(file),
          [task, file](const Eigen::VectorXd& x) { return mujoco::file_task_evaluation(*task, x, file); }};
}

void run_mujoco_evaluate(const TaskCliOptions& o, const ResolvedTask& r, const TaskParams& tp, bool json) {
  const WhipTask& task = *r.task;
  const std::string& path = *o.model.model_file;
  const mujoco::MjcfFile file = task_file(o);
  const mujoco::FileTaskEvaluation e = mujoco::evaluate_on_file(task, tp.params, file);
  if (json) {
    nlohmann::json j = minimum_json(e.L_star, e.t_star);
    j.update(movement_json(tp.params, task.parameter_names()));
    j.update({{"engine", "mujoco"},
              {"mujoco_version", mujoco::version()},
              {"model_file", path},
              {"contacts", e.contacts},
              {"contacts_max", e.contacts_max},
              {"dt", e.h},
              {"steps", e.steps},
              {"task", to_string(task.kind())},
              {"movement", to_string(task.space().family)},
              {"time_convention", "the state after step k has time k*dt"}});
    print_json(j);
    return;
  }
  fmt::print("task {} on '{}' with MuJoCo {} (the file as it is: contacts on, its Euler at dt = {:g})\n",
             to_string(task.kind()), path, mujoco::version(), e.h);
  fmt::print("L*  = {:.6f} m   (minimum tip-to-target distance over MuJoCo's steps)\n", e.L_star);
  fmt::print("t*  = {:.4f} s   (state after step k has time k*dt)\n", e.t_star);
  fmt::print("contacts: at most {} at one step\n", e.contacts_max);
}
#else
studies::TaskOptimizationOptions::Engine mujoco_task_engine(const TaskCliOptions&, const ResolvedTask&) {
  throw InputError("--engine mujoco: this build has no MuJoCo");
}

void run_mujoco_evaluate(const TaskCliOptions&, const ResolvedTask&, const TaskParams&, bool) {
  throw InputError("--engine mujoco: this build has no MuJoCo");
}
#endif

}  // namespace whip::cli
