#include "apps/cli/optimize_report.hpp"

#include <algorithm>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/output_flags.hpp"
#include "apps/studies/study_json.hpp"

namespace whip::cli {

void print_optimization_json(const WhipTask& task, const studies::TaskOptimizationOptions& o,
                             const studies::TaskOptimization& opt) {
  print_json(studies::to_json(opt, task, o));
}

void print_optimization_text(const ResolvedTask& r, const studies::TaskOptimizationOptions& o,
                             const studies::TaskOptimization& opt) {
  const WhipTask& task = *r.task;
  const PolishedResult& pr = opt.result;
  const OptimizerResult& res = pr.global;
  fmt::print("task {} ({}), {} movement, {} with {} evaluations ({} failed), {:.2f} s wall ({:.4f} s per evaluation) "
             "on {} thread{}\n",
             to_string(task.kind()), r.model_description, to_string(task.space().family), res.algorithm,
             res.evaluations, opt.failed, res.wall_s, res.wall_s / std::max(1, res.evaluations), opt.threads,
             opt.threads == 1 ? "" : "s");
  if (opt.replayed > 0)
    fmt::print("resumed: {} evaluations replayed from {}/evaluations.csv, {} simulated{}\n", opt.replayed, o.out_dir,
               opt.simulated, opt.simulated == 0 ? " (the run had finished: nothing left to do)" : "");
  if (!o.polish.algorithm.empty()) {
    fmt::print("global L* = {:.6f} m; polish {} from {} start(s), {} evaluations:\n", res.best_value, o.polish.algorithm,
               pr.local.size(), pr.local_evaluations());
    for (std::size_t k = 0; k < pr.local.size(); ++k)
      fmt::print("  polish-{}: L* = {:.6f} m in {} evaluations ({})\n", k + 1, pr.local[k].best_value,
                 pr.local[k].evaluations, pr.local[k].stop_reason);
    fmt::print("split: {} global + {} local = {} evaluations; best from {}\n", res.evaluations, pr.local_evaluations(),
               pr.evaluations(), pr.best_phase);
  }
  if (task.options().objective == TaskObjectiveKind::tip_speed)
    fmt::print("objective tip-speed (minimises -|v_tip|max): |v_tip|max = {:.6f} m/s at t = {:.4f} s\n",
               opt.best.tip_speed_max, opt.best.t_tip_speed_max);
  if (opt.best.hit_measured)
    fmt::print("objective hit: {} (the last nodes within {:.6f} m of the target at t = {:.4f} s)\n",
               opt.best.hit ? "hit" : "no hit", opt.best.hit_distance, opt.best.t_hit_distance);
  if (opt.robust)
    fmt::print("objective robust {}: {:.6f} over {} motor-noise draws ({:g} rad, {:g} s; {} failed)\n",
               to_string(opt.robust->statistic), opt.robust->value, opt.robust->values.size(), o.robust->noise.angles,
               o.robust->noise.durations, opt.robust->failed);
  if (o.engine)
    fmt::print("engine mujoco (the model file as it is, contacts on): L* = {:.6f} m at t* = {:.4f} s over its steps\n",
               opt.best.L_star, opt.best.t_star);
  else
    fmt::print("L* = {:.6f} m at t* = {:.4f} s; between steps L*c = {:.6f} m at {:.5f} s\n", opt.best.L_star,
             opt.best.t_star, opt.best.L_star_continuous, opt.best.t_star_continuous);
  const auto& names = task.parameter_names();
  for (std::size_t i = 0; i < names.size(); ++i) fmt::print("  {:<7} = {:+.6f}\n", names[i], pr.best_params[i]);
}

}  // namespace whip::cli
