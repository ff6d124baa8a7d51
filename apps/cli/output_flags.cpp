#include "apps/cli/output_flags.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/io/parallel.hpp"
#include "core/io/provenance.hpp"
#include "core/io/schema_version.hpp"

namespace whip::cli {

CLI::Option* add_json_flag(CLI::App& app, bool& json, const std::string& shape) {
  return app.add_flag("--json", json, "Print one JSON object " + shape + " instead of the text")->group("Output");
}

CLI::Option* add_quiet_flag(CLI::App& app, bool& quiet) {
  return app.add_flag("--quiet", quiet, "No progress line on stderr (errors and warnings are still printed)")
      ->group("Output");
}

void print_json(const nlohmann::json& j, int indent) { fmt::print("{}\n", with_schema_version(j).dump(indent)); }

void warn_if_fewer_threads(int requested, int used) {
  if (requested > used)
    fmt::print(stderr, "whip: warning: --threads {}: ran on {} (at most one per work item and {} in all)\n", requested,
               used, max_worker_threads);
}

}  // namespace whip::cli
