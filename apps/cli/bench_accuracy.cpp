#include "apps/cli/bench_accuracy.hpp"

#include <fmt/format.h>

#include "apps/cli/task_options.hpp"
#include "optimize/best_known.hpp"
#include "apps/studies/engine_timing.hpp"

namespace whip::cli {

nlohmann::json accuracy_cost_rows(int rounds) {
  nlohmann::json rows = nlohmann::json::array();
  const std::vector<BestKnown> all = best_known_results();
  for (const auto& [task, whip] : {std::pair<const char*, const char*>{"planar", "short"},
                                   {"planar", "long"},
                                   {"planar", "fitted"},
                                   {"spatial", "fitted"}}) {
    const BestKnown* known = &all.front();
    for (const BestKnown& k : all)
      if (k.task == task && k.whip == whip && k.target == 1 && k.movement == "single") known = &k;
    TaskCliOptions thesis;
    TaskCliOptions converged;
    converged.accuracy = "converged";
    const ResolvedTask a = resolve_preset_task(thesis, task, whip, 1);
    const ResolvedTask b = resolve_preset_task(converged, task, whip, 1);
    const std::vector<double> wall = time_evaluations({a.task.get(), b.task.get()}, known->params_vector(), rounds);
    rows.push_back({{"case", fmt::format("{} {} (best-known single)", task, whip)},
                    {"dt_converged", b.task->options().integrator.dt},
                    {"integrator_converged", to_string(b.task->options().integrator.kind)},
                    {"wall_s_thesis", wall[0]},
                    {"wall_s_converged", wall[1]},
                    {"ratio", wall[1] / wall[0]}});
  }
  return rows;
}

void print_accuracy_cost(const nlohmann::json& rows, int rounds) {
  fmt::print("\nthe converged task's cost per evaluation (RK4 or imex + closest approach in continuous time) against the "
             "thesis setting (semi-implicit Euler at h = 1e-4, step minimum): median of {} alternating rounds\n",
             rounds);
  fmt::print("| case | converged scheme, step [s] | thesis [ms] | converged [ms] | ratio |\n|---|---|---|---|---|\n");
  for (const auto& r : rows)
    fmt::print("| {} | {} {:g} | {:.1f} | {:.1f} | {:.2f}x |\n", r["case"].get<std::string>(),
               r["integrator_converged"].get<std::string>(), r["dt_converged"].get<double>(),
               1e3 * r["wall_s_thesis"].get<double>(),
               1e3 * r["wall_s_converged"].get<double>(), r["ratio"].get<double>());
}

}  // namespace whip::cli
