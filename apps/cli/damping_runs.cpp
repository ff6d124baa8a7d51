#include "apps/cli/damping_runs.hpp"

#include <CLI/CLI.hpp>

#include "apps/cli/flag_names.hpp"
#include "apps/cli/list_parse.hpp"

namespace whip::cli {

void add_dampings_option(CLI::App& app, std::string& list) {
  app.add_option("--dampings", list,
                 "Run for each joint damping b in LIST (every node; e.g. 0,0.0005,0.001 as figures 5-1, 5-2). "
                 "Default: the model's b; with --plot, its b times 0, 1/2 and 1")
      ->type_name("LIST");
}

std::vector<studies::DampingRun> damping_runs(const ModelConfig& base, const std::string& list, bool plotting) {
  const std::vector<double> values = list.empty() ? std::vector<double>{} : parse_distinct_list(list, "--dampings");
  return with_flags({{"damping", "--dampings item"}}, [&] { return studies::damping_runs(base, values, plotting); });
}

}  // namespace whip::cli
