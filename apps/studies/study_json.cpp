#include "apps/studies/study_json.hpp"

#include <algorithm>

#include "optimize/result_json.hpp"

namespace whip::studies {
namespace {

using nlohmann::json;

std::vector<double> as_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

json polish_json(const TaskOptimizationOptions& o, const PolishedResult& pr) {
  if (o.polish.algorithm.empty()) return nullptr;
  json polish = {{"algorithm", o.polish.algorithm}, {"evaluations", pr.local_evaluations()}, {"starts", json::array()}};
  for (std::size_t k = 0; k < pr.local.size(); ++k) {
    json start = whip::optimum_json(pr.local[k].best_value);
    start.update({{"from", as_vector(pr.starts[k])},
                  {"evaluations", pr.local[k].evaluations},
                  {"stop_reason", pr.local[k].stop_reason}});
    polish["starts"].push_back(start);
  }
  return polish;
}

}  // namespace

json optimum_json(const TaskOptimization& r, const WhipTask& task, bool robust_objective) {
  TaskEvaluation best = r.best;
  if (task.options().objective == TaskObjectiveKind::L_star && !robust_objective) best.L_star = r.result.best_value;
  json j = to_json(best);
  j.update(movement_json(r.result.best_params, task.parameter_names()));
  j.update({{"movement", to_string(task.space().family)},
            {"evaluations", r.result.evaluations()},
            {"objective", to_string(task.options().objective)},
            {"provenance", to_json(r.provenance)}});
  if (r.robust) j["robust"] = to_json(*r.robust);
  return j;
}

json partial_optimum_json(const Eigen::VectorXd& params, double value, int evaluations, const WhipTask& task,
                          const Provenance& provenance, bool robust_objective) {
  const TaskObjectiveKind objective = task.options().objective;
  const bool speed = objective == TaskObjectiveKind::tip_speed;  // the value is -|v_tip|max then
  const auto known = [](bool is, double v) { return is ? std::optional<double>(v) : std::nullopt; };
  json j = whip::partial_optimum_json(known(objective == TaskObjectiveKind::L_star && !robust_objective, value),
                                      known(speed && value < failed_evaluation_penalty, -value), speed);
  j.update(movement_json(params, task.parameter_names()));
  j.update({{"partial", true},
            {"movement", to_string(task.space().family)},
            {"evaluations", evaluations},
            {"objective", to_string(objective)},
            {"provenance", to_json(provenance)}});
  return j;
}

json to_json(const TaskOptimization& r, const WhipTask& task, const TaskOptimizationOptions& o) {
  const PolishedResult& pr = r.result;
  const OptimizerResult& global = pr.global;
  json j = optimum_json(r, task, o.robust.has_value());
  j.update({{"global_evaluations", global.evaluations},
            {"polish_evaluations", pr.local_evaluations()},
            {"best_phase", pr.best_phase},
            {"global_L_star", global.best_value},
            {"polish", polish_json(o, pr)},
            {"failed_evaluations", r.failed},
            {"replayed_evaluations", r.replayed},
            {"simulated_evaluations", r.simulated},
            {"wall_s", pr.wall_s()},
            {"seconds_per_evaluation", pr.wall_s() / std::max(1, pr.evaluations())},
            {"algorithm", global.algorithm},
            {"seed", o.optimizer.seed},
            {"threads", r.threads},
            {"task", to_string(task.kind())},
            {"stop_reason", global.stop_reason}});
  if (r.robust && o.robust)
    j["robust"].update({{"noise_rad", o.robust->noise.angles}, {"noise_s", o.robust->noise.durations},
                        {"seed", o.robust->seed}});
  if (o.engine) j["engine"] = "mujoco";
  return j;
}

}  // namespace whip::studies
