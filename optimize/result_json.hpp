// The one serialisation of the whip task's results (issue 32): the keys of an
// evaluation, an optimum, a best-known movement and a thesis optimum are
// written and read here alone. The CLI's --json, best.json, the sweep records
// and tables, and the Python module's dicts are all built from these
// functions, so one result has one set of names everywhere (docs/results.md).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "optimize/best_known.hpp"
#include "optimize/robust_objective.hpp"
#include "optimize/thesis_data.hpp"
#include "optimize/whip_task.hpp"

namespace whip {

// One evaluation: ok, message, cause, failure_time, L_star, t_star,
// L_star_continuous, t_star_continuous, tip_at_min, steps; tip_speed_max and
// t_tip_speed_max when measured (and ok); hit, hit_distance, t_hit_distance and
// hit_node when measured.
nlohmann::json to_json(const TaskEvaluation& e);
// The keys to_json writes, read back (a sweep record, a resumed file); an
// absent key keeps TaskEvaluation's default, so that older records read.
TaskEvaluation evaluation_from_json(const nlohmann::json& j);

// The settings an evaluation ran under: task, movement, names, target,
// integrator, dt, accuracy, objective, and hit_criterion with the hit objective.
nlohmann::json task_context_json(const WhipTask& task);

// The minimum alone, {"L_star", "t_star"}: an engine that reports nothing else
// (MuJoCo on a model file, apps/mujoco/mj_task.hpp).
nlohmann::json minimum_json(double L_star, double t_star);

// A movement's parameters: {"params": [...], "names": [...]}.
nlohmann::json movement_json(const Eigen::VectorXd& params, const std::vector<std::string>& names);
// The optimum of one search of the L* objective: {"L_star": value} (null when
// not known), and its "params" where given.
nlohmann::json optimum_json(std::optional<double> L_star);
nlohmann::json optimum_json(double L_star, const Eigen::VectorXd& params);
// The best point so far of an interrupted optimisation: L_star (null unless the
// objective is L* itself), L_star_continuous (null: not re-evaluated), and
// tip_speed_max with the tip-speed objective (null until a point succeeded).
nlohmann::json partial_optimum_json(std::optional<double> L_star, std::optional<double> tip_speed_max, bool speed);
// The robust objective's statistic at a point: statistic, value, draws, failed.
nlohmann::json to_json(const RobustEvaluation& r);

// The embedded tables' entries (data/movements/best_known.json, data/thesis/optima.json).
BestKnown best_known_from_json(const nlohmann::json& j);
ThesisOptimum thesis_optimum_from_json(const nlohmann::json& j);
nlohmann::json to_json(const ThesisOptimum& o);  // params, L_star, table

// The sweep table's evaluation columns (apps/studies/sweep_merge.cpp): their
// names (the JSON keys) and one record's cells, the tip speed's with `speed`.
std::vector<std::string> evaluation_columns(bool speed);
std::vector<std::string> evaluation_cells(const nlohmann::json& record, bool speed);

}  // namespace whip
