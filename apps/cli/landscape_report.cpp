#include "apps/cli/landscape_report.hpp"

#include <cmath>

#include <fmt/format.h>
#include <fmt/ranges.h>

namespace whip::cli {

nlohmann::json statistics_json(const SampleStatistics& s) {
  auto column = [&](double ParameterStatistics::*field) {
    std::vector<double> v;
    for (const auto& p : s.parameters) v.push_back(p.*field);
    return v;
  };
  auto finite_or_null = [](const std::vector<double>& v) {
    nlohmann::json a = nlohmann::json::array();
    for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
    return a;
  };
  return {{"source", s.source},
          {"samples", s.samples},
          {"threshold", s.threshold},
          {"parameters", s.names},
          {"mean", column(&ParameterStatistics::mean)},
          {"std", column(&ParameterStatistics::std)},
          {"max", column(&ParameterStatistics::max)},
          {"min", column(&ParameterStatistics::min)},
          {"cov", finite_or_null(column(&ParameterStatistics::cov))},
          {"se", finite_or_null(column(&ParameterStatistics::se))}};
}

void print_statistics(const SampleStatistics& s) {
  fmt::print("statistics ({}):\n", s.source);
  fmt::print("  {:<8}", "");
  for (const auto& n : s.names) fmt::print("{:>10}", n);
  fmt::print("\n");
  const std::pair<const char*, double ParameterStatistics::*> rows[] = {
      {"Mean", &ParameterStatistics::mean}, {"Std.", &ParameterStatistics::std}, {"Max", &ParameterStatistics::max},
      {"Min", &ParameterStatistics::min},   {"C.O.V.", &ParameterStatistics::cov}, {"S.E.", &ParameterStatistics::se}};
  for (const auto& [label, field] : rows) {
    fmt::print("  {:<8}", label);
    for (const auto& p : s.parameters) {
      const double v = p.*field;
      if (std::isfinite(v))
        fmt::print("{:>10.4f}", v);
      else
        fmt::print("{:>10}", "-");
    }
    fmt::print("\n");
  }
}

nlohmann::json grid_json(const std::vector<std::string>& names, const LandscapeGrid& grid, double step, bool slice,
                         bool json) {
  const std::string& name_a = names[static_cast<std::size_t>(grid.axis_a)];
  const std::string& name_b = names[static_cast<std::size_t>(grid.axis_b)];
  nlohmann::json fixed = nlohmann::json::object();
  for (int i = 0; i < grid.base.size(); ++i)
    if (i != grid.axis_a && i != grid.axis_b) fixed[names[static_cast<std::size_t>(i)]] = grid.base[i];
  if (!json) {
    fmt::print("grid: {} x {} = {} points, {} in [{:.4f}, {:.4f}] x {} in [{:.4f}, {:.4f}] in steps of {:g}\n",
               grid.a.size(), grid.b.size(), grid.size(), name_a, grid.a.front(), grid.a.back(), name_b,
               grid.b.front(), grid.b.back(), step);
    std::vector<std::string> f;
    for (const auto& [k, v] : fixed.items()) f.push_back(fmt::format("{} = {:.4f}", k, v.get<double>()));
    fmt::print("held at the {}: {}\n", slice ? "centre" : "mean", fmt::join(f, ", "));
  }
  return {{"param_a", name_a},
          {"param_b", name_b},
          {"n_a", grid.a.size()},
          {"n_b", grid.b.size()},
          {"points", grid.size()},
          {"step", step},
          {"a_range", {grid.a.front(), grid.a.back()}},
          {"b_range", {grid.b.front(), grid.b.back()}},
          {"fixed", fixed}};
}

nlohmann::json run_json(const studies::LandscapeStudyResult& r, const studies::LandscapeRun& run) {
  const int a = r.grid.axis_a, b = r.grid.axis_b;
  const LandscapeResult& res = run.result;
  return {{"damping", run.damping},
          {"model", run.model},
          {"L_min", run.L_min},
          {"argmin", {{r.names[static_cast<std::size_t>(a)], run.argmin[a]}, {r.names[static_cast<std::size_t>(b)], run.argmin[b]}}},
          {"L_max", run.L_max},
          {"L_mean", run.L_mean},
          {"failed", res.failed},
          {"wall_s", res.wall_s},
          {"evaluations_per_s", static_cast<double>(res.L.size()) / std::max(1e-9, res.wall_s)},
          {"thread_seconds_per_evaluation", run.thread_seconds_per_evaluation}};
}

void print_run(const studies::LandscapeStudyResult& r, const studies::LandscapeRun& run) {
  const int a = r.grid.axis_a, b = r.grid.axis_b;
  fmt::print("b = {:<7g} L* min {:.6f} m at ({} = {:.4f}, {} = {:.4f}), max {:.6f}, mean {:.6f}, {} failed; "
             "{:.1f} s wall on {} threads ({:.4f} s per evaluation per thread)\n",
             run.damping, run.L_min, r.names[static_cast<std::size_t>(a)], run.argmin[a],
             r.names[static_cast<std::size_t>(b)], run.argmin[b], run.L_max, run.L_mean, run.result.failed,
             run.result.wall_s, r.threads, run.thread_seconds_per_evaluation);
}

}  // namespace whip::cli
