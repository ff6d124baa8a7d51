// `whip optimize`: find the movement that brings the whip tip to the target
// (thesis §7.3), with NLopt, optionally polished by a local method from the best
// distinct global points (--polish); the study is apps/studies/task_study.hpp.
// Every evaluation is appended to DIR/evaluations.csv with its phase and
// flushed as it completes; a live progress line goes to stderr.
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "apps/cli/commands.hpp"
#include "apps/cli/list_parse.hpp"
#include "apps/cli/number_option.hpp"
#include "apps/cli/optimize_objective.hpp"
#include "apps/cli/optimize_report.hpp"
#include "apps/cli/output_flags.hpp"
#include "apps/cli/progress.hpp"
#include "apps/cli/task_options.hpp"

namespace whip::cli {
namespace {

struct OptimizeCliOptions {
  TaskCliOptions task;
  ObjectiveCliOptions objective;
  studies::TaskOptimizationOptions study;
  std::string x0;  // start point (default: the midpoint of the bounds)
  bool json = false;
  bool quiet = false;
};

const FlagNames& optimize_flag_names() {
  static const FlagNames names = [] {
    FlagNames n = {{"start point", "--x0"}, {"polish starts", "--polish-starts"},
                   {"polish evaluations", "--polish-evals"}, {"polish", "--polish"},
                   {"threads", "--threads"}, {"population", "--population"}};
    for (const auto& f : task_flag_names()) n.push_back(f);
    return n;
  }();
  return names;
}

void run_optimize(OptimizeCliOptions o) {
  prepare_task_options(o.objective, o.task);
  const ResolvedTask r = resolve_task(o.task);
  const WhipTask& task = *r.task;
  apply_optimize_objective(o.objective, o.task, r, o.study);
  if (!o.x0.empty())
    o.study.x0 = parse_vector(o.x0, "--x0", task.parameter_count(), fmt::format("{}", fmt::join(task.parameter_names(), ",")));
  if (!o.study.out_dir.empty() && !o.study.resume && !o.study.force &&
      std::filesystem::exists(std::filesystem::path(o.study.out_dir) / "evaluations.csv"))
    throw InputError(fmt::format("--out {}: the folder already holds an evaluation log: expected --resume to continue "
                                 "it, --force to overwrite it, or another folder",
                                 o.study.out_dir));
  if (o.study.resume && o.study.force) throw InputError("--resume with --force: expected at most one of them");
  if ((o.study.resume || o.study.force) && o.study.out_dir.empty())
    throw InputError(fmt::format("{} without --out: expected --out DIR, the folder of the run to {}",
                                 o.study.resume ? "--resume" : "--force", o.study.resume ? "continue" : "overwrite"));
  const PolishOptions& p = o.study.polish;
  if (p.algorithm.empty() && (p.evaluations != 0 || p.starts != 1))
    throw InputError(fmt::format("{} {} without --polish: expected --polish bobyqa, sbplx or nelder-mead as well (it "
                                 "would have no effect)",
                                 p.evaluations != 0 ? "--polish-evals" : "--polish-starts",
                                 p.evaluations != 0 ? p.evaluations : p.starts));
  if (!o.study.polish.algorithm.empty() && o.study.polish.evaluations == 0)
    throw InputError("--polish: expected --polish-evals N as well (the local evaluation budget)");
  const int threads =
      with_flags(optimize_flag_names(), [&] { return studies::optimization_threads(o.study, task.parameter_count()); });
  ProgressLine progress(fmt::format("evaluation ({} thread{})", threads, threads == 1 ? "" : "s"), o.study.budget(),
                        !o.quiet);
  const studies::TaskOptimization opt = with_flags(optimize_flag_names(), [&] {
    return studies::optimize_task(task, o.study, [&](int k, double best) {
      const bool speed = task.options().objective == TaskObjectiveKind::tip_speed;
      progress.update(k, speed ? fmt::format("best |v_tip| {:.3f} m/s", -best) : fmt::format("best L {:.5f} m", best));
    });
  });
  progress.finish();
  if (o.json)
    print_optimization_json(task, o.study, opt);
  else
    print_optimization_text(r, o.study, opt);
}

}  // namespace

void register_optimize(CLI::App& app) {
  auto o = std::make_shared<OptimizeCliOptions>();
  CLI::App* sub = app.add_subcommand("optimize", "Optimise the arm movement that brings the whip tip to the target");
  add_task_options(*sub, o->task);
  add_objective_option(*sub, o->task);
  add_accuracy_option(*sub, o->task);
  add_optimize_objective_options(*sub, o->objective);
  OptimizerOptions& opt = o->study.optimizer;
  PolishOptions& polish = o->study.polish;
  sub->add_option("--algorithm", opt.algorithm,
                  "direct-l (default, GN_DIRECT_L), direct, direct-l-rand, esch, ags, isres, crs2, nelder-mead, sbplx, "
                  "bobyqa; batch-parallel: cmaes, pso, gaco (see --threads)");
  sub->add_option("--evals", opt.max_evaluations, "Evaluation budget " + default_note(opt.max_evaluations));
  sub->add_option("--seed", opt.seed, "Seed of the stochastic algorithms " + default_note(opt.seed));
  add_integer_option(*sub, "--population", opt.population,
                     "Batch algorithms: points per generation (default cmaes 4 + 3 ln n, pso 20, gaco 63)");
  add_integer_option(*sub, "--threads", o->study.threads,
                     "Batch algorithms: threads evaluating each generation; with --robust and the others: threads "
                     "evaluating the draws " + default_note(o->study.threads) +
                         "; 0: all cores; the result does not depend on it");
  sub->add_option("--x0", o->x0, "Start point (default: the midpoint of the bounds)")->type_name("LIST");
  sub->add_option("--polish", polish.algorithm,
                  "After the global run, polish with a local method: bobyqa, sbplx or nelder-mead");
  sub->add_option("--polish-evals", polish.evaluations, "Local evaluation budget, split over the starts");
  sub->add_option("--polish-starts", polish.starts,
                  "Polish from the K best distinct global points " + default_note(polish.starts) +
                      "; distinct: some coordinate differs by more than 5% of its bound's width");
  sub->add_option("--out", o->study.out_dir, "Directory for evaluations.csv and best.json")->type_name("DIR");
  sub->add_flag("--resume", o->study.resume,
                "Continue the killed or finished run in --out DIR: replay its evaluations.csv (checked point by point), "
                "simulate only the rest; --evals may be larger");
  sub->add_flag("--force", o->study.force, "Overwrite the evaluation log in --out DIR instead of refusing");
  add_json_flag(*sub, o->json, "{L_star, params, evaluations, wall_s, algorithm, ...}");
  add_quiet_flag(*sub, o->quiet);
  sub->callback([o] { run_optimize(*o); });
}

}  // namespace whip::cli
