// `whip bench`'s cost of the converged task (issue 34): one whole evaluation
// with --accuracy converged against the thesis setting (semi-implicit Euler at
// 1e-4, the step minimum), timed alternately at a best-known movement.
#pragma once
#include <nlohmann/json.hpp>

namespace whip::cli {

// One row per case: {case, dt_converged, integrator_converged, wall_s_thesis, wall_s_converged, ratio}.
nlohmann::json accuracy_cost_rows(int rounds);
void print_accuracy_cost(const nlohmann::json& rows, int rounds);

}  // namespace whip::cli
