// `--dampings LIST`: one model, several joint dampings b (thesis figures 5-1
// and 5-2 compare b = 0, 0.0005 and 0.001).
#pragma once
#include <string>
#include <vector>

#include "core/presets.hpp"

namespace CLI {
class App;
}

namespace whip::cli {

struct DampingRun {
  double damping = 0.0;  // node 1's b (every node's, for a uniform whip)
  ModelConfig config;
};

// Registers --dampings LIST on `app`, writing the text into `list`.
void add_dampings_option(CLI::App& app, std::string& list);

// The runs: each b of `list` set on every node (as --damping does); without a
// list, the model itself, or, when `plotting`, the model with its dampings
// scaled by 0, 1/2 and 1 ({0, 0.0005, 0.001} for b = 0.001, the figures'
// columns). Throws InputError on a bad item (not a finite number >= 0).
std::vector<DampingRun> damping_runs(const ModelConfig& base, const std::string& list, bool plotting);

}  // namespace whip::cli
