#include "apps/cli/output_flags.hpp"

#include <CLI/CLI.hpp>

namespace whip::cli {

CLI::Option* add_json_flag(CLI::App& app, bool& json, const std::string& shape) {
  return app.add_flag("--json", json, "Print one JSON object " + shape + " instead of the text")->group("Output");
}

CLI::Option* add_quiet_flag(CLI::App& app, bool& quiet) {
  return app.add_flag("--quiet", quiet, "No progress line on stderr (errors and warnings are still printed)")
      ->group("Output");
}

}  // namespace whip::cli
