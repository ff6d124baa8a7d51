// The one serialisation of a task optimisation (issue 32): best.json, `whip
// optimize --json`, the Python module's Task.optimize and a sweep's optimize
// points are built from these functions, whose keys come from
// optimize/result_json.hpp.
#pragma once
#include <nlohmann/json.hpp>

#include "apps/studies/task_study.hpp"

namespace whip::studies {

// The optimum (best.json): the best point's evaluation (its L_star the
// search's own value when the objective is L* itself), the movement, the
// evaluations, the objective, robust (statistic, value, draws, failed) with a
// robust objective, and the provenance.
nlohmann::json optimum_json(const TaskOptimization& r, const WhipTask& task, bool robust_objective);
// The best point so far of an interrupted optimisation (best.json marked
// partial): `value` is the objective's, L_star only when that is L* itself.
nlohmann::json partial_optimum_json(const Eigen::VectorXd& params, double value, int evaluations,
                                    const WhipTask& task, const Provenance& provenance, bool robust_objective);
// The optimum and the search's record: global and polish evaluations and
// starts, failures, resumed evaluations, algorithm, seed, threads, stop
// reason, timings, and the robust objective's options.
nlohmann::json to_json(const TaskOptimization& r, const WhipTask& task, const TaskOptimizationOptions& o);

}  // namespace whip::studies
