#include "apps/cli/optimize_objective.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/cli/engine_evaluate.hpp"
#include "apps/cli/number_option.hpp"
#include "core/error.hpp"

namespace whip::cli {

void add_optimize_objective_options(CLI::App& app, ObjectiveCliOptions& o) {
  add_engine_option(app, o.engine);
  const std::string g = "Robust objective";
  app.add_option("--robust", o.robust,
                 "Minimise the mean or the worst objective over motor-noise draws of the movement, the same draws "
                 "for every candidate (docs/results.md)")
      ->type_name("mean|worst")
      ->group(g);
  const RobustOptions defaults;
  add_integer_option(app, "--robust-draws", o.draws, "Draws per evaluation " + default_note(defaults.draws))->group(g);
  add_number_option(app, "--robust-noise", o.noise,
                    "Standard deviation of the normal added to every joint angle [rad] " +
                        default_note(defaults.noise.angles))
      ->group(g);
  add_number_option(app, "--robust-noise-duration", o.noise_duration,
                    "Standard deviation of the normal added to every duration [s] " +
                        default_note(defaults.noise.durations))
      ->group(g);
  add_integer_option(app, "--robust-seed", o.seed, "Seed of the draws " + default_note(defaults.seed))->group(g);
}

void prepare_task_options(const ObjectiveCliOptions& o, TaskCliOptions& task) {
  task.model.file_runs_as_is = o.engine == "mujoco";
}

namespace {

RobustOptions robust_options(const ObjectiveCliOptions& o) {
  RobustOptions r;
  r.statistic = parse_robust_statistic(o.robust);
  if (o.draws) r.draws = *o.draws;
  if (o.noise) r.noise.angles = *o.noise;
  if (o.noise_duration) r.noise.durations = *o.noise_duration;
  if (o.seed) r.seed = *o.seed;
  return r;
}

}  // namespace

void apply_optimize_objective(const ObjectiveCliOptions& o, const TaskCliOptions& task, const ResolvedTask& r,
                              studies::TaskOptimizationOptions& study) {
  if (o.robust.empty()) {
    const char* given = o.draws ? "--robust-draws" : o.noise ? "--robust-noise" : o.noise_duration ? "--robust-noise-duration"
                        : o.seed ? "--robust-seed" : nullptr;
    if (given) throw InputError(fmt::format("{} without --robust: expected --robust mean or worst as well (it would "
                                            "have no effect)", given));
  } else {
    if (o.robust != "mean" && o.robust != "worst")
      throw InputError(fmt::format("--robust {}: expected mean or worst", o.robust));
    if (o.engine != "ours") throw InputError("--robust with --engine mujoco: expected at most one of them");
    static const FlagNames names = {{"robust draws", "--robust-draws"},
                                    {"robust angle noise", "--robust-noise"},
                                    {"robust duration noise", "--robust-noise-duration"}};
    study.robust = with_flags(names, [&] {
      RobustOptions robust = robust_options(o);
      robust.validate();
      return robust;
    });
  }
  if (mujoco_engine(o.engine, task)) study.engine = mujoco_task_engine(task, r);
}

}  // namespace whip::cli
