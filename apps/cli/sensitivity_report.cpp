#include "apps/cli/sensitivity_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace whip::cli {
namespace {

nlohmann::json search_json(const studies::SensitivitySearch& s) {
  return {{"last_hit_step", s.last_hit},
          {"first_miss_step", s.first_miss > 0 ? nlohmann::json(s.first_miss) : nlohmann::json(nullptr)},
          {"stop", s.stop},
          {"miss_distance", s.first_miss > 0 ? nlohmann::json(s.miss_distance) : nlohmann::json(nullptr)},
          {"evaluations", s.evaluations}};
}

}  // namespace

nlohmann::json sensitivity_json(const studies::SensitivityResult& r, const std::string& csv, const std::string& figure) {
  nlohmann::json rows = nlohmann::json::array();
  for (const auto& row : r.rows)
    rows.push_back({{"parameter", row.name},
                    {"base", row.base},
                    {"lower", r.lower(row)},
                    {"upper", r.upper(row)},
                    {"down", search_json(row.down)},
                    {"up", search_json(row.up)}});
  return {{"base_hit", r.base.ok && r.base.hit},
          {"base_hit_distance", r.base.hit_distance},
          {"base_L_star", r.base.L_star},
          {"step", r.step},
          {"max_steps", r.max_steps},
          {"rows", rows},
          {"evaluations", r.evaluations},
          {"threads", r.threads},
          {"wall_s", r.wall_s},
          {"csv", csv},
          {"figure", figure.empty() ? nlohmann::json(nullptr) : nlohmann::json(figure)}};
}

void print_sensitivity_text(const WhipTask& task, const studies::SensitivityResult& r, const std::string& csv,
                            const std::string& figure) {
  fmt::print("movement: {} (the last {} nodes within {:.6f} m of the target at t = {:.4f} s; L* = {:.6f} m)\n",
             r.base.ok && r.base.hit ? "hits" : "misses", task.options().hit.nodes, r.base.hit_distance,
             r.base.t_hit_distance, r.base.L_star);
  fmt::print("{:<8} {:>10} {:>10} {:>10} {:>9} {:>9}  stops (down / up)\n", "param", "base", "lower", "upper",
             "-offset", "+offset");
  for (const auto& row : r.rows)
    fmt::print("{:<8} {:>+10.4f} {:>+10.4f} {:>+10.4f} {:>9.3f} {:>9.3f}  {} / {}\n", row.name, row.base, r.lower(row),
               r.upper(row), row.down.last_hit * r.step, row.up.last_hit * r.step, row.down.stop, row.up.stop);
  fmt::print("{} evaluations on {} thread(s) in {:.1f} s (step {:g}, at most {} steps either way)\n", r.evaluations,
             r.threads, r.wall_s, r.step, r.max_steps);
  fmt::print("table written to {}\n", csv);
  if (!figure.empty()) fmt::print("figure written to {}\n", figure);
}

}  // namespace whip::cli
