// The `whip` command line: creates the App, registers the subcommands and maps
// errors to exit codes (see ExitCode in apps/commands.hpp).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "apps/cli/commands.hpp"
#include "core/error.hpp"

#ifndef WHIP_VERSION
#define WHIP_VERSION "unknown"
#endif

namespace {

// Every error is reported as exactly one line on stderr.
int fail(int code, std::string message) {
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  fmt::print(stderr, "whip: error: {}\n", message);
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace whip::cli;
  try {
    CLI::App app{"whip: a human arm holding a whip, modelled as a chain of point-mass pendula"};
    app.set_version_flag("--version", "whip " WHIP_VERSION);
    app.require_subcommand(1);
    app.footer(
        "Exit codes: 0 ok, 2 bad input (bad option, value, list or model file), 3 numerical failure (singular "
        "state / divergence), 1 internal error.\nRun 'whip <command> --help' for a command's options.");

    // ---- subcommands: one register line each (declared in apps/commands.hpp) ----
    register_info(app);
    register_forward(app);
    register_evaluate(app);
    register_optimize(app);
    register_simulate(app);
    register_energy(app);
    register_integrators(app);
    register_landscape(app);
    register_compare_optimizers(app);
    register_modes(app);
    register_fit(app);
    register_spectrum(app);
    register_decay_fit(app);
    register_export_mjcf(app);
    register_crosscheck(app);
    register_bench(app);

    // Name an unknown or missing command (CLI11 would only say "A subcommand is required").
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) commands.push_back(sub->get_name());
    if (argc < 2)
      return fail(exit_bad_input,
                  fmt::format("no command given: expected one of {} (run 'whip --help')", fmt::join(commands, ", ")));
    const std::string first = argv[1];
    if (first.empty() || first[0] != '-') {
      if (std::find(commands.begin(), commands.end(), first) == commands.end())
        return fail(exit_bad_input, fmt::format("command '{}' is unknown: expected one of {} (run 'whip --help')",
                                                first, fmt::join(commands, ", ")));
    }

    try {
      app.parse(argc, argv);  // the chosen subcommand's callback runs here
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
      return fail(exit_bad_input, std::string(e.what()) + " (run 'whip --help')");
    }
    return exit_ok;
  } catch (const whip::InputError& e) {
    return fail(exit_bad_input, e.what());
  } catch (const NumericalError& e) {
    return fail(exit_numerical, e.what());
  } catch (const PlotError& e) {
    return fail(exit_internal, e.what());
  } catch (const std::exception& e) {
    return fail(exit_internal, fmt::format("internal error: {}", e.what()));
  } catch (...) {
    return fail(exit_internal, "internal error: unknown exception");
  }
}
