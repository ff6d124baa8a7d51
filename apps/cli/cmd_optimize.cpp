// `whip optimize`: find the movement that brings the whip tip to the target
// (thesis §7.3), with NLopt (apps/studies/task_study.hpp). Every evaluation is
// appended to DIR/evaluations.csv and flushed as it completes; a live progress
// line goes to stderr.
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/commands.hpp"
#include "apps/cli/progress.hpp"
#include "apps/cli/task_options.hpp"

namespace whip::cli {
namespace {

struct OptimizeCliOptions {
  TaskCliOptions task;
  OptimizerOptions optimizer;
  std::string out_dir;
  bool json = false;
  bool quiet = false;
};

void run_optimize(const OptimizeCliOptions& o) {
  o.optimizer.validate();
  const ResolvedTask r = resolve_task(o.task);
  const TaskKind kind = r.task->kind();
  ProgressLine progress("evaluation", o.optimizer.max_evaluations, !o.quiet, 50);
  const studies::TaskOptimization opt = with_flags(task_flag_names(), [&] {
    return studies::optimize_task(*r.task, o.optimizer, o.out_dir, [&](int k, double best) {
      progress.update(k, fmt::format("best L {:.5f} m", best));
    });
  });
  progress.finish();
  const OptimizerResult& res = opt.result;
  const std::vector<std::string> names = task_parameter_names(kind);
  const std::vector<double> params(res.best_params.data(), res.best_params.data() + res.best_params.size());
  if (o.json) {
    nlohmann::json j = {{"L_star", res.best_value},
                        {"t_star", opt.best.t_star},
                        {"params", params},
                        {"names", names},
                        {"evaluations", res.evaluations},
                        {"failed_evaluations", opt.failed},
                        {"wall_s", res.wall_s},
                        {"seconds_per_evaluation", res.wall_s / std::max(1, res.evaluations)},
                        {"algorithm", res.algorithm},
                        {"seed", o.optimizer.seed},
                        {"task", to_string(kind)},
                        {"stop_reason", res.stop_reason}};
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("task {} ({}), {} with {} evaluations ({} failed), {:.2f} s wall ({:.4f} s per evaluation)\n",
             to_string(kind), r.model_description, res.algorithm, res.evaluations, opt.failed, res.wall_s,
             res.wall_s / std::max(1, res.evaluations));
  fmt::print("L* = {:.6f} m at t* = {:.4f} s\n", res.best_value, opt.best.t_star);
  for (std::size_t i = 0; i < names.size(); ++i) fmt::print("  {:<7} = {:+.6f}\n", names[i], params[i]);
}

}  // namespace

void register_optimize(CLI::App& app) {
  auto o = std::make_shared<OptimizeCliOptions>();
  CLI::App* sub = app.add_subcommand("optimize", "Optimise the arm movement that brings the whip tip to the target");
  add_task_options(*sub, o->task);
  sub->add_option("--algorithm", o->optimizer.algorithm,
                  "direct-l (default, GN_DIRECT_L), direct, direct-l-rand, esch, ags, isres, crs2, nelder-mead, sbplx, "
                  "bobyqa");
  sub->add_option("--evals", o->optimizer.max_evaluations, "Evaluation budget (default 600)");
  sub->add_option("--seed", o->optimizer.seed, "Seed of the stochastic algorithms (default 0)");
  sub->add_option("--out", o->out_dir, "Directory for evaluations.csv and best.json")->type_name("DIR");
  sub->add_flag("--quiet", o->quiet, "No progress line");
  sub->add_flag("--json", o->json, "Print one JSON object {L_star, params, evaluations, wall_s, algorithm, ...}");
  sub->callback([o] { run_optimize(*o); });
}

}  // namespace whip::cli
