// The printed result of `whip optimize`: one JSON object, or text.
#pragma once
#include "apps/cli/task_options.hpp"

namespace whip::cli {

void print_optimization_json(const WhipTask& task, const studies::TaskOptimizationOptions& options,
                             const studies::TaskOptimization& result);
void print_optimization_text(const ResolvedTask& task, const studies::TaskOptimizationOptions& options,
                             const studies::TaskOptimization& result);

}  // namespace whip::cli
