#include "apps/cli/landscape_options.hpp"

#include <sstream>

#include <fmt/format.h>

#include "apps/cli/list_parse.hpp"
#include "core/error.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::cli {

const FlagNames& landscape_flag_names() {
  static const FlagNames f = {{"threads", "--threads"}, {"damping", "--dampings item"},
                              {"slice parameter", "--vary parameter"}, {"slice parameters", "--vary"},
                              {"ranges", "--ranges"}, {"output file", "--out"}, {"threshold", "--threshold"}};
  return f;
}

void set_statistics_or_slice(const LandscapeCliOptions& o, studies::LandscapeStudyOptions& s) {
  const bool slice = !o.around.empty();
  if (slice && (!o.from.empty() || !o.ranges.empty()))
    throw InputError("--around with --from or --ranges: expected exactly one of them");
  if (!slice && !o.vary.empty()) throw InputError("--vary without --around: expected --around LIST|thesis for a slice");
  if (!slice && o.from.empty() == o.ranges.empty())
    throw InputError(
        "expected exactly one of --from FILE (an evaluations.csv), --ranges thesis|FILE.json and --around LIST|thesis");
  if (o.threshold && o.from.empty())
    throw InputError("--threshold without --from: expected it only with --from (it selects the logged evaluations)");
  if (o.half_width && !slice)
    throw InputError("--half-width without --around: expected it only with --around (the slice's width)");
  if (o.threshold && !(*o.threshold > 0.0))
    throw InputError(fmt::format("--threshold {}: expected a distance > 0 m", *o.threshold));
  if (!slice) {
    s.statistics = with_flags(landscape_flag_names(), [&] {
      return o.from.empty() ? studies::statistics_from_ranges(o.ranges)
                            : studies::statistics_from_log(o.from, o.threshold.value_or(o.default_threshold));
    });
    return;
  }
  const double half_width = o.half_width.value_or(o.default_half_width);
  if (!(half_width > 0.0)) throw InputError(fmt::format("--half-width {}: expected a width > 0", half_width));
  if (!(o.step <= 2.0 * half_width))
    throw InputError(fmt::format("--step {}: expected at most the slice's width 2 x --half-width = {:g}", o.step,
                                 2.0 * half_width));
  studies::LandscapeSlice sl;
  const MovementSpace space = movement_space(s.task.kind, s.task.movement, arm_dof(s.task.model.arm));
  if (o.around == "thesis") {
    if (space.family != MovementFamily::single)
      throw InputError("--around thesis: expected --movement single (table 8.2 holds single movements)");
    if (s.task.kind != TaskKind::spatial || !o.task.target.empty())
      throw InputError("--around thesis: expected --task spatial with --target-index 1|2|3 (table 8.2), not --target");
    sl.centre = thesis_spatial_optimum(o.task.target_index).params_vector();
  } else {
    sl.centre = parse_vector(o.around, "--around", space.size(),
                             fmt::format("{} {} movement parameters", to_string(s.task.kind), to_string(space.family)));
  }
  std::stringstream ss(o.vary);
  std::vector<std::string> pair;
  for (std::string item; std::getline(ss, item, ',');) pair.push_back(item);
  if (pair.size() != 2 || pair[0] == pair[1])
    throw InputError(fmt::format("--vary '{}': expected two different parameter names, e.g. phi_1f,D", o.vary));
  sl.param_a = pair[0];
  sl.param_b = pair[1];
  sl.half_width = half_width;
  s.slice = sl;
}

std::vector<double> landscape_dampings(const LandscapeCliOptions& o) {
  if (!o.damping_values.empty() && o.damping_sweep)
    throw InputError("--dampings and --damping-sweep both given: expected at most one of them");
  std::vector<double> d = o.damping_sweep ? studies::default_damping_sweep() : std::vector<double>{};
  if (!o.damping_values.empty()) d = parse_distinct_list(o.damping_values, "--dampings");
  if (!d.empty() && o.task.model.damping)
    throw InputError("--damping with --dampings or --damping-sweep: expected only one way to set the damping");
  return d;
}

}  // namespace whip::cli
