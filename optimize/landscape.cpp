#include "optimize/landscape.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "core/checked_number.hpp"
#include "core/error.hpp"
#include "core/size_budget.hpp"
#include "optimize/thesis_data.hpp"

namespace whip {

SampleStatistics sample_statistics(const EvaluationLog& log, double threshold) {
  check_finite(threshold, "threshold");
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < log.size(); ++i)
    if (log.ok[i] && log.values[i] < threshold) kept.push_back(i);
  const auto n = static_cast<int>(kept.size());
  if (n < 2)
    throw InputError(fmt::format("{} of {} evaluations have L < {}: expected at least 2 for the statistics (raise "
                                 "the threshold or run a longer optimisation)",
                                 n, log.size(), threshold));
  SampleStatistics s;
  s.names = log.names;
  s.samples = n;
  s.threshold = threshold;
  s.source = fmt::format("{} of {} evaluations with L < {}", n, log.size(), threshold);
  for (std::size_t j = 0; j < log.names.size(); ++j) {
    const auto J = static_cast<Eigen::Index>(j);
    ParameterStatistics p;
    double sum = 0.0;
    p.max = -INFINITY;
    p.min = INFINITY;
    for (std::size_t i : kept) {
      const double v = log.params[i][J];
      sum += v;
      p.max = std::max(p.max, v);
      p.min = std::min(p.min, v);
    }
    p.mean = sum / n;
    double ss = 0.0;
    for (std::size_t i : kept) ss += (log.params[i][J] - p.mean) * (log.params[i][J] - p.mean);
    p.std = std::sqrt(ss / (n - 1));
    p.cov = p.mean != 0.0 ? std::abs(p.std / p.mean) : INFINITY;
    p.se = p.std / std::sqrt(static_cast<double>(n));
    s.parameters.push_back(p);
  }
  return s;
}

SampleStatistics parse_statistics_json(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{} is not valid JSON: {}", source, e.what()));
  }
  if (j.is_object() && j.contains("statistics")) j = nlohmann::json(j.at("statistics"));  // the output of `whip landscape`
  SampleStatistics s;
  s.source = source;
  try {
    s.names = j.at("parameters").get<std::vector<std::string>>();
    const std::size_t n = s.names.size();
    if (n < 2) throw InputError(fmt::format("{}: expected at least 2 parameters", source));
    auto column = [&](const char* key, bool required) {
      if (!j.contains(key)) {
        if (required) throw InputError(fmt::format("{} has no \"{}\": expected a list of {} numbers", source, key, n));
        return std::vector<double>(n, NAN);
      }
      auto v = j.at(key).get<std::vector<double>>();
      if (v.size() != n)
        throw InputError(fmt::format("{} \"{}\" has {} values: expected {} (one per parameter)", source, key, v.size(), n));
      return v;
    };
    const auto mean = column("mean", true), sd = column("std", true), mx = column("max", true), mn = column("min", true);
    const auto cov = column("cov", false), se = column("se", false);
    for (std::size_t i = 0; i < n; ++i) {
      if (!(mn[i] <= mx[i]))
        throw InputError(fmt::format("{} {}: min {} > max {}: expected min <= max", source, s.names[i], mn[i], mx[i]));
      s.parameters.push_back({mean[i], sd[i], mx[i], mn[i], cov[i], se[i]});
    }
    s.samples = j.value("samples", 0);
    s.threshold = j.value("threshold", 0.05);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: {}: expected the data/thesis/table_7_4.json format", source, e.what()));
  }
  return s;
}

SampleStatistics thesis_table_7_4() { return parse_statistics_json(thesis_data("table_7_4"), "thesis table 7.4"); }

std::vector<double> grid_axis(double min, double max, double step) {
  check_positive(step, "grid step");
  if (!(min <= max) || !std::isfinite(min) || !std::isfinite(max))
    throw InputError(fmt::format("grid range [{}, {}]: expected finite min <= max", min, max));
  const double steps = (max - min) / step;
  if (steps > 1e7) throw InputError(fmt::format("grid range [{}, {}] in steps of {}: expected at most 1e7 points", min, max, step));
  const auto k_max = static_cast<long>(std::floor(steps * (1.0 + 1e-9) + 1e-9));
  std::vector<double> v(static_cast<std::size_t>(k_max + 1));
  for (long k = 0; k <= k_max; ++k) v[static_cast<std::size_t>(k)] = min + step * static_cast<double>(k);
  return v;
}

Eigen::VectorXd LandscapeGrid::point(std::size_t i) const {
  Eigen::VectorXd p = base;
  p[axis_a] = a[i / b.size()];
  p[axis_b] = b[i % b.size()];
  return p;
}

namespace {

// The size budget of a grid: at most max_grid_points evaluations, its results within the memory budget.
LandscapeGrid checked_grid(LandscapeGrid g) {
  const std::int64_t points = checked_product(static_cast<std::int64_t>(g.a.size()), static_cast<std::int64_t>(g.b.size()),
                                              "landscape grid points");
  if (points > max_grid_points)
    throw InputError(fmt::format("landscape grid points = {} x {} = {}: expected at most {} (the size budget)",
                                 g.a.size(), g.b.size(), points, max_grid_points));
  check_memory(points, 3, sizeof(double), "the landscape's results");
  return g;
}

}  // namespace

LandscapeGrid make_landscape_grid(const SampleStatistics& stats, double step) {
  const auto n = static_cast<int>(stats.parameters.size());
  if (n < 2) throw InputError("the landscape needs at least 2 parameters");
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) {
    return stats.parameters[static_cast<std::size_t>(x)].std > stats.parameters[static_cast<std::size_t>(y)].std;
  });
  LandscapeGrid g;
  g.axis_a = std::min(order[0], order[1]);
  g.axis_b = std::max(order[0], order[1]);
  g.base.resize(n);
  for (int i = 0; i < n; ++i) g.base[i] = stats.parameters[static_cast<std::size_t>(i)].mean;
  const auto& pa = stats.parameters[static_cast<std::size_t>(g.axis_a)];
  const auto& pb = stats.parameters[static_cast<std::size_t>(g.axis_b)];
  g.a = grid_axis(pa.min, pa.max, step);
  g.b = grid_axis(pb.min, pb.max, step);
  return checked_grid(std::move(g));
}

LandscapeGrid make_slice_grid(const Eigen::VectorXd& centre, int axis_a, int axis_b, double half_width, double step,
                              const Eigen::VectorXd& lower, const Eigen::VectorXd& upper) {
  const auto n = static_cast<int>(centre.size());
  if (axis_a < 0 || axis_b >= n || axis_a >= axis_b)
    throw InputError(fmt::format("slice axes {}, {}: expected two different parameters of {}", axis_a, axis_b, n));
  check_positive(half_width, "slice half-width");
  auto axis = [&](int i) {
    const double lo = std::max(lower[i], centre[i] - half_width), hi = std::min(upper[i], centre[i] + half_width);
    if (!(lo <= hi))
      throw InputError(fmt::format("slice centre {} of parameter {} lies outside its bounds [{}, {}]", centre[i], i,
                                   lower[i], upper[i]));
    return grid_axis(lo, hi, step);
  };
  LandscapeGrid g;
  g.axis_a = axis_a;
  g.axis_b = axis_b;
  g.base = centre;
  g.a = axis(axis_a);
  g.b = axis(axis_b);
  return checked_grid(std::move(g));
}

}  // namespace whip
