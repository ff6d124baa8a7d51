// The robustness analysis of thesis §7.5: the statistics of table 7.4 for the
// evaluations of an optimisation with L < 0.05 m, and the landscape of L* on a
// 2-D grid over the two most dispersed parameters, the others held at their
// mean (figures 7-12, 7-13).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimize/whip_task.hpp"

namespace whip {

// An optimisation's evaluation log (apps/studies/evaluation_log.hpp reads and
// writes its evaluations.csv).
struct EvaluationLog {
  std::vector<std::string> names;  // the parameter columns, in order
  std::vector<Eigen::VectorXd> params;
  std::vector<double> values;  // L
  std::vector<bool> ok;
  std::size_t size() const { return values.size(); }
};

// Table 7.4's measures of one parameter. std is the sample standard deviation
// (divisor N - 1); C.O.V. = |std / mean|; S.E. = std / sqrt(N) (thesis footnote 1).
struct ParameterStatistics {
  double mean = 0.0, std = 0.0, max = 0.0, min = 0.0, cov = 0.0, se = 0.0;
};

struct SampleStatistics {
  std::vector<std::string> names;
  std::vector<ParameterStatistics> parameters;  // one per name
  int samples = 0;
  double threshold = 0.05;
  std::string source;  // where the numbers came from
};

// The statistics of the evaluations with ok and L < threshold (strictly).
// Throws InputError when fewer than 2 evaluations qualify.
SampleStatistics sample_statistics(const EvaluationLog& log, double threshold = 0.05);
// The data/thesis/table_7_4.json format: {"parameters": [names], "mean": [...],
// "std", "max", "min", optional "cov", "se", "samples", "threshold"}, or the
// JSON output of `whip landscape`, whose "statistics" object has that format.
SampleStatistics parse_statistics_json(const std::string& text, const std::string& source);
// Table 7.4 itself (embedded from data/thesis/table_7_4.json).
SampleStatistics thesis_table_7_4();

// min + step k for k = 0 .. floor((max - min) / step) (with a 1e-9 relative
// allowance, so a range that is a whole number of steps keeps its end point).
std::vector<double> grid_axis(double min, double max, double step);

// The grid: parameter axis_a (outer, rows) against axis_b (inner), the other
// parameters at `base`. Point i is (a[i / b.size()], b[i % b.size()]).
struct LandscapeGrid {
  int axis_a = 0, axis_b = 1;
  std::vector<double> a, b;
  Eigen::VectorXd base;
  std::size_t size() const { return a.size() * b.size(); }
  Eigen::VectorXd point(std::size_t i) const;
};

// The two parameters with the highest std (ties: the lower index), in
// ascending index order; each ranges over [min, max] of the statistics in
// `step`s; the others are held at their mean.
LandscapeGrid make_landscape_grid(const SampleStatistics& stats, double step = 0.01);

// A 2-D slice through `centre` (e.g. an optimum; the spatial task's 9
// parameters have no table 7.4): parameters axis_a < axis_b each over
// centre +- half_width, clipped to [lower, upper], in `step`s from the low end;
// the others at the centre. Throws InputError for bad axes or widths.
LandscapeGrid make_slice_grid(const Eigen::VectorXd& centre, int axis_a, int axis_b, double half_width, double step,
                              const Eigen::VectorXd& lower, const Eigen::VectorXd& upper);

// L* at every grid point (apps/studies/landscape_study.hpp evaluates them on
// the point runner).
struct LandscapeResult {
  std::vector<double> L;       // per grid point (failed_evaluation_penalty when it failed)
  std::vector<double> t_star;  // per grid point
  std::vector<char> ok;        // per grid point
  int failed = 0;
  double wall_s = 0.0;
  std::size_t argmin = 0;  // the grid point of the smallest L
};

}  // namespace whip
