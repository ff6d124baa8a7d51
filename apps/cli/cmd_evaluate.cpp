// `whip evaluate`: one whip-task simulation for given movement parameters (or --params thesis / authors):
// L*, t* and the tip at the minimum, the hit with --objective hit; the trajectory CSV (--out, --sample-rate).
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/engine_evaluate.hpp"
#include "apps/cli/named_params.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/task_options.hpp"
#include "core/error.hpp"
#include "core/io/provenance.hpp"
#include "optimize/result_json.hpp"
#include "optimize/task_settings.hpp"

namespace whip::cli {
namespace {

struct EvaluateOptions {
  TaskCliOptions task;
  std::string params;
  std::string trajectory;
  std::string engine = "ours";
  double trajectory_rate = studies::default_trajectory_rate;
  bool old_names = false;  // --trajectory or --trajectory-rate given: errors name the options as typed
  bool json = false;
  bool quiet = false;
};

// The evaluation (optimize/result_json.hpp) with the settings it ran under.
void print_evaluation_json(const WhipTask& task, const TaskParams& tp, const studies::TaskRun& run) {
  nlohmann::json j = to_json(run.evaluation);
  j.update(task_context_json(task));
  j.update(movement_json(tp.params, task.parameter_names()));
  j["wall_s"] = run.wall_s;
  j["time_convention"] = "the state after step k has time k*dt";
  if (tp.thesis_L_star) j["thesis_L_star"] = *tp.thesis_L_star;
  if (tp.source == "authors") j["params_source"] = "authors";
  j["provenance"] = to_json(make_provenance(task_settings_text(task)));
  print_json(j);
}

void print_text(const ResolvedTask& r, const studies::TaskRun& run, const TaskParams& tp, int target_index) {
  const WhipTask& task = *r.task;
  const TaskEvaluation& e = run.evaluation;
  const Vec3& target = task.options().target;
  const bool converged = task.options().accuracy == TaskAccuracy::converged;
  fmt::print("task {} ({}), {} at dt = {:g}{}\n", to_string(task.kind()), r.model_description,
             to_string(task.options().integrator.kind), task.options().integrator.dt,
             converged ? ", accuracy converged (L* in continuous time)" : "");
  fmt::print("L*  = {:.6f} m   (minimum tip-to-target distance)\n", e.L_star);
  if (tp.thesis_L_star) fmt::print("      table 8.2 gives {:.6f} m for target {}\n", *tp.thesis_L_star, target_index);
  fmt::print("t*  = {:.4f} s   (state after step k has time k*dt)\n", e.t_star);
  fmt::print("L*c = {:.6f} m at t = {:.6f} s   (closest approach between steps, interpolated)\n", e.L_star_continuous,
             e.t_star_continuous);
  fmt::print("tip = ({:.6f}, {:.6f}, {:.6f}) m, target ({:.4f}, {:.4f}, {:.4f}) m\n", e.tip_at_min.x(),
             e.tip_at_min.y(), e.tip_at_min.z(), target.x(), target.y(), target.z());
  fmt::print("|v_tip|max = {:.6f} m/s at t = {:.4f} s   (largest tip speed over the steps)\n", e.tip_speed_max,
             e.t_tip_speed_max);
  if (e.hit_measured)
    fmt::print("hit = {}: node {} within {:.6f} m of the target at t = {:.4f} s   (the last {} nodes, <= {:g} m)\n",
               e.hit ? "yes" : "no", e.hit_node, e.hit_distance, e.t_hit_distance, task.options().hit.nodes,
               task.options().hit.radius);
  fmt::print("{} steps in {:.3f} s ({:.3f} us/step)\n", e.steps, run.wall_s,
             1e6 * run.wall_s / static_cast<double>(e.steps));
}

void run_evaluate(EvaluateOptions o) {
  o.task.model.file_runs_as_is = o.engine == "mujoco";
  studies::TaskSetupOptions setup = task_setup_options(o.task);
  setup.track_tip_speed = true;  // the report always gives the peak tip speed
  const ResolvedTask r = with_flags(task_flag_names(), [&] { return studies::make_task(setup); });
  const WhipTask& task = *r.task;
  const TaskParams tp = task_params(o.params, task, o.task);
  if (mujoco_engine(o.engine, o.task)) return run_mujoco_evaluate(o.task, r, tp, o.json);
  FlagNames flags = task_flag_names();
  if (o.old_names) flags.insert(flags.begin(), {{"trajectory file", "--trajectory"}, {"trajectory rate", "--trajectory-rate"}});
  const studies::TaskRun run = with_flags(flags, [&] {
    return studies::evaluate_task(task, tp.params, o.trajectory, o.trajectory_rate);
  });
  const TaskEvaluation& e = run.evaluation;
  if (!e.ok) throw NumericalError(fmt::format("evaluation failed: {}", e.message), e.failure_time, {}, e.cause);
  if (o.json)
    print_evaluation_json(task, tp, run);
  else
    print_text(r, run, tp, o.task.target_index);
}

}  // namespace

void register_evaluate(CLI::App& app) {
  auto o = std::make_shared<EvaluateOptions>();
  CLI::App* sub = app.add_subcommand("evaluate", "One whip-task simulation: L*, t* and the tip at the minimum");
  add_task_options(*sub, o->task);
  add_objective_option(*sub, o->task);
  add_accuracy_option(*sub, o->task);
  sub->add_option("--params", o->params,
                  "Movement parameters (--movement single): planar phi_1i,phi_2i,phi_1f,phi_2f,D; spatial phi_i (4), "
                  "phi_f (4), D; the other families' in docs/results.md; or "
                  "'thesis': table 8.2's optimum for --target-index 1..3, 'authors': the authors' later movement "
                  "for --target-index 1..6 (spatial)")
      ->type_name("LIST")
      ->required();
  add_engine_option(*sub, o->engine);
  sub->add_option("--out", o->trajectory, "Write the trajectory CSV here (for `whip animate`)")->type_name("FILE.csv");
  add_number_option(*sub, "--sample-rate", o->trajectory_rate, "Trajectory samples per second [Hz] " + default_note(o->trajectory_rate))
      ->type_name("FLOAT");
  // The old names of --out and --sample-rate, hidden, until 0.3.0 (CHANGELOG.md).
  sub->add_option("--trajectory", o->trajectory)->group("")->each([o](const std::string&) { o->old_names = true; });
  add_number_option(*sub, "--trajectory-rate", o->trajectory_rate, "")->group("")->each([o](const std::string&) {
    o->old_names = true;
  });
  add_json_flag(*sub, o->json, "{L_star, t_star, tip_at_min, ...}");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_evaluate(*o); });
}

}  // namespace whip::cli
