#include "apps/cli/compare_report.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "apps/cli/output_flags.hpp"
#include "optimize/result_json.hpp"

namespace whip::cli {
namespace {

nlohmann::json table_json(const studies::ComparisonStudyOptions& o, const studies::ComparisonStudyResult& r) {
  nlohmann::json t = nlohmann::json::object();
  for (const auto& w : o.whips)
    for (const auto& a : o.algorithms) {
      const ValueSummary& s = r.table.at(w).at(a);
      nlohmann::json c = {{"n", s.n}, {"mean", s.mean}, {"sd", s.sd}, {"min", s.min}, {"max", s.max}};
      const bool known = r.thesis.count(w) && r.thesis.at(w).count(a);
      c["thesis"] = known ? nlohmann::json(r.thesis.at(w).at(a)) : nlohmann::json(nullptr);
      t[w][a] = c;
    }
  return t;
}

nlohmann::json runs_json(const studies::ComparisonStudyResult& r) {
  nlohmann::json jr = nlohmann::json::array();
  for (const auto& run : r.runs) {
    nlohmann::json j = optimum_json(run.result.best_value, run.result.best_params);
    j.update({{"whip", run.problem},
              {"algorithm", run.algorithm},
              {"seed", run.stochastic ? nlohmann::json(run.seed) : nlohmann::json(nullptr)},
              {"evaluations", run.result.evaluations},
              {"failed", run.failed},
              {"wall_s", run.result.wall_s},
              {"stop_reason", run.result.stop_reason}});
    jr.push_back(j);
  }
  return jr;
}

}  // namespace

void print_comparison_json(const studies::ComparisonStudyOptions& o, const studies::ComparisonStudyResult& r,
                           const std::string& out_dir) {
  const nlohmann::json j = {{"evaluations", o.evaluations},
                            {"seeds", o.seeds},
                            {"first_seed", o.first_seed},
                            {"whips", o.whips},
                            {"algorithms", o.algorithms},
                            {"table", table_json(o, r)},
                            {"runs", runs_json(r)},
                            {"threads", r.threads},
                            {"wall_s", r.wall_s},
                            {"total_evaluations", r.total_evaluations},
                            {"out", out_dir.empty() ? nlohmann::json(nullptr) : nlohmann::json(out_dir)}};
  print_json(j);
}

void print_comparison_table(const studies::ComparisonStudyOptions& o, const studies::ComparisonStudyResult& r) {
  fmt::print("minimum L* [m] within {} evaluations; stochastic algorithms: mean ± sd over {} seeds ({}..{})\n",
             o.evaluations, o.seeds, o.first_seed, o.first_seed + static_cast<unsigned>(o.seeds) - 1);
  constexpr int width = 20;
  fmt::print("{:<10}", "");
  for (const auto& a : o.algorithms) fmt::print("{:>{}}", a, width);
  fmt::print("\n");
  for (const auto& w : o.whips) {
    fmt::print("{:<10}", w);
    for (const auto& a : o.algorithms) {
      const std::string c = studies::comparison_cell(r.table.at(w).at(a), algorithm_is_stochastic(a));
      // "±" is one column wide but two bytes in UTF-8.
      const int pad = width + (c.find("±") != std::string::npos ? 1 : 0);
      fmt::print("{:>{}}", c, pad);
    }
    fmt::print("\n");
    if (!r.thesis.count(w)) continue;
    fmt::print("{:<10}", "  thesis");
    for (const auto& a : o.algorithms)
      fmt::print("{:>{}}", r.thesis.at(w).count(a) ? fmt::format("{:.4f}", r.thesis.at(w).at(a)) : "-", width);
    fmt::print("\n");
  }
  fmt::print("{} runs, {} evaluations in {:.1f} s wall on {} threads ({:.4f} s per evaluation per thread)\n",
             r.runs.size(), r.total_evaluations, r.wall_s, r.threads,
             r.wall_s * r.threads / static_cast<double>(std::max(1L, r.total_evaluations)));
}

}  // namespace whip::cli
