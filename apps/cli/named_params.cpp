#include "apps/cli/named_params.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "apps/cli/list_parse.hpp"
#include "core/error.hpp"
#include "optimize/authors_data.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::cli {

TaskParams task_params(const std::string& arg, const WhipTask& task, const TaskCliOptions& o) {
  TaskParams r;
  if (arg != "thesis" && arg != "authors") {
    r.source = "list";
    r.params = parse_vector(arg, "--params", task.parameter_count(),
                            fmt::format("{} {} movement parameters ({})", to_string(task.kind()),
                                        to_string(task.space().family), fmt::join(task.parameter_names(), ",")));
    return r;
  }
  const bool thesis = arg == "thesis";
  const char* holds = thesis ? "table 8.2 holds single movements" : "the authors' movements are single movements";
  if (task.space().family != MovementFamily::single)
    throw InputError(fmt::format("--params {}: expected --movement single ({})", arg, holds));
  // Table 8.2's optima belong to its targets; the authors' rows may be tried elsewhere (their later
  // T1-T3 files put the targets at 1.995 m, docs/authors-targets.md).
  if (task.kind() != TaskKind::spatial || (thesis && !o.target.empty()))
    throw InputError(fmt::format("--params {}: expected --task spatial with --target-index {} ({}){}", arg,
                                 thesis ? "1|2|3" : "1..6", thesis ? "table 8.2" : "the authors' mov_arrs rows",
                                 thesis ? ", not --target" : ""));
  r.source = arg;
  if (thesis) {
    const ThesisOptimum table = thesis_spatial_optimum(o.target_index);
    r.params = table.params_vector();
    r.thesis_L_star = table.L_star;
  } else {
    r.params = authors_movement(o.target_index);
  }
  return r;
}

}  // namespace whip::cli
