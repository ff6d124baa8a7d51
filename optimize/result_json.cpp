#include "optimize/result_json.hpp"

#include <cmath>

#include <fmt/format.h>

#include "optimize/objective_kind.hpp"

namespace whip {
namespace {

using nlohmann::json;

std::vector<double> as_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }
json vec3(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// A number or absent/null as NaN (the verification columns of best_known.json).
double number_or_nan(const json& j, const char* key) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : std::nan("");
}

std::string cell(const json& v) { return v.is_number() ? fmt::format("{:.17g}", v.get<double>()) : ""; }

}  // namespace

json minimum_json(double L_star, double t_star) { return {{"L_star", L_star}, {"t_star", t_star}}; }

json to_json(const TaskEvaluation& e) {
  json j = minimum_json(e.L_star, e.t_star);
  j.update({{"ok", e.ok},
            {"message", e.message},  // why it failed: empty when ok, and so the cause; failure_time -1
            {"cause", e.cause},
            {"failure_time", e.failure_time},
            {"L_star_continuous", e.L_star_continuous},
            {"t_star_continuous", e.t_star_continuous},
            {"tip_at_min", vec3(e.tip_at_min)},
            {"steps", e.steps}});
  if (e.ok && e.tip_speed_measured) {
    j["tip_speed_max"] = e.tip_speed_max;
    j["t_tip_speed_max"] = e.t_tip_speed_max;
  }
  if (e.hit_measured) {
    j["hit"] = e.hit;
    j["hit_distance"] = e.hit_distance;
    j["t_hit_distance"] = e.t_hit_distance;
    j["hit_node"] = e.hit_node;
  }
  return j;
}

TaskEvaluation evaluation_from_json(const json& j) {
  TaskEvaluation e;
  e.ok = j.value("ok", e.ok);
  e.L_star = j.value("L_star", e.L_star);
  e.t_star = j.value("t_star", e.t_star);
  e.L_star_continuous = j.value("L_star_continuous", e.L_star_continuous);
  e.t_star_continuous = j.value("t_star_continuous", e.t_star_continuous);
  if (j.contains("tip_at_min")) {
    const auto p = j.at("tip_at_min").get<std::vector<double>>();
    if (p.size() == 3) e.tip_at_min = Vec3(p[0], p[1], p[2]);
  }
  e.steps = j.value("steps", e.steps);
  e.tip_speed_measured = j.contains("tip_speed_max");
  e.tip_speed_max = j.value("tip_speed_max", e.tip_speed_max);
  e.t_tip_speed_max = j.value("t_tip_speed_max", e.t_tip_speed_max);
  e.hit_measured = j.contains("hit");
  e.hit = j.value("hit", e.hit);
  e.hit_distance = j.value("hit_distance", e.hit_distance);
  e.t_hit_distance = j.value("t_hit_distance", e.t_hit_distance);
  e.hit_node = j.value("hit_node", e.hit_node);
  e.message = j.value("message", e.message);
  e.cause = j.value("cause", e.cause);
  e.failure_time = j.value("failure_time", e.failure_time);
  return e;
}

json task_context_json(const WhipTask& task) {
  const TaskOptions& o = task.options();
  json j = {{"task", to_string(task.kind())},
            {"movement", to_string(task.space().family)},
            {"names", task.parameter_names()},
            {"target", vec3(o.target)},
            {"integrator", to_string(o.integrator.kind)},
            {"dt", o.integrator.dt},
            {"accuracy", to_string(o.accuracy)},
            {"objective", to_string(o.objective)}};
  if (o.measures_hit()) j["hit_criterion"] = {{"nodes", o.hit.nodes}, {"radius", o.hit.radius}};
  return j;
}

json movement_json(const Eigen::VectorXd& params, const std::vector<std::string>& names) {
  return {{"params", as_vector(params)}, {"names", names}};
}

json optimum_json(std::optional<double> L_star) { return {{"L_star", L_star ? json(*L_star) : json()}}; }

json optimum_json(double L_star, const Eigen::VectorXd& params) {
  json j = optimum_json(L_star);
  j["params"] = as_vector(params);
  return j;
}

json partial_optimum_json(std::optional<double> L_star, std::optional<double> tip_speed_max, bool speed) {
  json j = optimum_json(L_star);
  j["L_star_continuous"] = nullptr;
  if (speed) j["tip_speed_max"] = tip_speed_max ? json(*tip_speed_max) : json();
  return j;
}

json to_json(const RobustEvaluation& r) {
  return {{"statistic", to_string(r.statistic)}, {"value", r.value}, {"draws", r.values}, {"failed", r.failed}};
}

BestKnown best_known_from_json(const json& j) {
  BestKnown b;
  b.task = j.at("task").get<std::string>();
  b.whip = j.at("whip").get<std::string>();
  b.target = j.value("target", 1);
  b.movement = j.at("movement").get<std::string>();
  b.params = j.at("params").get<std::vector<double>>();
  b.L_star = j.at("L_star").get<double>();
  b.L_star_continuous = j.value("L_star_continuous", b.L_star);
  b.L_star_half_step = j.value("L_star_half_step", b.L_star);
  b.L_star_cvode = number_or_nan(j, "L_star_cvode");
  b.L_star_converged = number_or_nan(j, "L_star_converged");
  b.L_star_r001 = number_or_nan(j, "L_star_r001");
  b.L_star_r002 = number_or_nan(j, "L_star_r002");
  b.L_star_mujoco_contacts = number_or_nan(j, "L_star_mujoco_contacts");
  b.converged = j.value("converged", false);
  b.evaluations = j.value("evaluations", 0);
  b.method = j.value("method", std::string());
  return b;
}

ThesisOptimum thesis_optimum_from_json(const json& j) {
  ThesisOptimum o;
  o.task = j.at("task").get<std::string>();
  o.whip = j.at("whip").get<std::string>();
  o.target = j.at("target").get<int>();
  o.table = j.at("table").get<std::string>();
  o.params = j.at("params").get<std::vector<double>>();
  o.L_star = j.at("L_star").get<double>();
  return o;
}

json to_json(const ThesisOptimum& o) { return {{"params", o.params}, {"L_star", o.L_star}, {"table", o.table}}; }

std::vector<std::string> evaluation_columns(bool speed) {
  std::vector<std::string> c = {"L_star", "t_star", "L_star_continuous", "ok"};
  if (speed) c.insert(c.end(), {"tip_speed_max", "t_tip_speed_max"});
  return c;
}

std::vector<std::string> evaluation_cells(const json& r, bool speed) {
  std::vector<std::string> cells;
  for (const char* k : {"L_star", "t_star", "L_star_continuous"}) cells.push_back(cell(r.at(k)));
  cells.emplace_back(r.at("ok").get<bool>() ? "1" : "0");
  if (speed)  // a failed evaluation reports no speed: empty cells
    for (const char* k : {"tip_speed_max", "t_tip_speed_max"}) cells.push_back(r.contains(k) ? cell(r.at(k)) : "");
  return cells;
}

}  // namespace whip
