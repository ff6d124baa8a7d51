// `--dampings LIST`: one model, several joint dampings b (thesis figures 5-1
// and 5-2 compare b = 0, 0.0005 and 0.001); see studies::damping_runs.
#pragma once
#include <string>
#include <vector>

#include "apps/studies/spectrum_study.hpp"

namespace CLI {
class App;
}

namespace whip::cli {

// Registers --dampings LIST on `app`, writing the text into `list`.
void add_dampings_option(CLI::App& app, std::string& list);

// studies::damping_runs for the list's values (empty: none given).
std::vector<studies::DampingRun> damping_runs(const ModelConfig& base, const std::string& list, bool plotting);

}  // namespace whip::cli
