// --json and --quiet: on every `whip` command, with one meaning each.
//   --json   print one JSON object on standard output instead of the text
//   --quiet  no progress line (apps/cli/progress.hpp) and no notes on standard
//            error; errors and warnings are still printed there
// Use in a subcommand: add_json_flag(*sub, o->json, "{L_star, t_star, ...}"); add_quiet_flag(*sub, o->quiet);
#pragma once
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace whip::cli {

// "Print one JSON object <shape> instead of the text".
CLI::Option* add_json_flag(CLI::App& app, bool& json, const std::string& shape);
CLI::Option* add_quiet_flag(CLI::App& app, bool& quiet);
// The --json output: `j` with its schema_version (core/io/provenance.hpp) on
// one line (indent < 0) or indented, and a newline.
void print_json(const nlohmann::json& j, int indent = -1);
// One warning line when a run used fewer threads than --threads asked for
// (core/io/parallel.hpp: one per work item, max_worker_threads in all).
void warn_if_fewer_threads(int requested, int used);

}  // namespace whip::cli
