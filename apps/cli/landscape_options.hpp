// The options of `whip landscape` and their translation into the landscape
// study's (apps/studies/landscape_study.hpp).
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "apps/cli/task_options.hpp"
#include "apps/studies/landscape_study.hpp"

namespace whip::cli {

struct LandscapeCliOptions {
  TaskCliOptions task;
  std::string from, ranges, around, vary;  // evaluations.csv; thesis|FILE; slice centre; its two parameters
  std::optional<double> half_width, threshold;  // defaults below (with --around; with --from)
  static constexpr double default_half_width = 0.1, default_threshold = 0.05;  // [rad or s], [m]
  double step = 0.01;
  int threads = 0;
  std::string damping_values, out;
  bool damping_sweep = false, stats_only = false, json = false, quiet = false, resume = false, force = false;  // resume: continue the CSV; force: overwrite it
};

// The study's quantities and their options, for with_flags().
const FlagNames& landscape_flag_names();
// --from / --ranges (the statistics) or --around / --vary (a slice) into `study`.
void set_statistics_or_slice(const LandscapeCliOptions& options, studies::LandscapeStudyOptions& study);
// --dampings or --damping-sweep (empty: the whip's own damping).
std::vector<double> landscape_dampings(const LandscapeCliOptions& options);

}  // namespace whip::cli
