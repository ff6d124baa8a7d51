#include "apps/damping_runs.hpp"

#include <algorithm>
#include <cmath>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/list_parse.hpp"
#include "core/error.hpp"

namespace whip::cli {

void add_dampings_option(CLI::App& app, std::string& list) {
  app.add_option("--dampings", list,
                 "Run for each joint damping b in LIST (every node; e.g. 0,0.0005,0.001 as figures 5-1, 5-2). "
                 "Default: the model's b; with --plot, its b times 0, 1/2 and 1")
      ->type_name("LIST");
}

std::vector<DampingRun> damping_runs(const ModelConfig& base, const std::string& list, bool plotting) {
  std::vector<DampingRun> runs;
  if (!list.empty()) {
    for (double b : parse_list(list, "--dampings")) {
      if (!(b >= 0.0)) throw InputError(fmt::format("--dampings item {}: expected a finite number >= 0", b));
      DampingRun r{b, base};
      r.config.whip.damping.assign(r.config.whip.damping.size(), b);
      runs.push_back(std::move(r));
    }
    return runs;
  }
  const std::vector<double>& b0 = base.whip.damping;
  const bool undamped = std::all_of(b0.begin(), b0.end(), [](double b) { return b == 0.0; });
  const std::vector<double> scales =
      plotting && !undamped ? std::vector<double>{0.0, 0.5, 1.0} : std::vector<double>{1.0};
  for (double s : scales) {
    DampingRun r{s * base.whip.damping.front(), base};
    for (double& b : r.config.whip.damping) b *= s;
    runs.push_back(std::move(r));
  }
  return runs;
}

}  // namespace whip::cli
