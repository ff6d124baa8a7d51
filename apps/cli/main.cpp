// The `whip` command line: creates the App, registers the subcommands and maps
// the library's errors (core/error.hpp) to the exit codes of
// apps/cli/exit_codes.hpp, here and nowhere else.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <system_error>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

#include "apps/cli/commands.hpp"
#include "apps/cli/exit_codes.hpp"
#include "apps/cli/parse_errors.hpp"
#include "apps/cli/signals.hpp"
#include "apps/cli/standard_output.hpp"
#include "core/error.hpp"
#include "core/io/interrupt.hpp"
#include "core/io/provenance.hpp"
#include "core/text.hpp"

namespace {

// Every error is reported as exactly one line on stderr.
int fail(int code, std::string message) {
  for (char& c : message)
    if (c == '\n' || c == '\r') c = ' ';
  fmt::print(stderr, "whip: error: {}\n", whip::shorten_message(message));
  return code;
}

// The optional parts this binary was built with.
std::string version_text() {
#if WHIP_WITH_MUJOCO
  const char* mujoco = "MuJoCo 2.2 cross-check: built";
#else
  const char* mujoco = "MuJoCo 2.2 cross-check: not built";
#endif
  return fmt::format("whip {} ({})\n{}", whip::whip_version(), whip::git_describe(), mujoco);
}

// ---- subcommands: one register line each (declared in apps/cli/commands.hpp) ----
void register_commands(CLI::App& app) {
  using namespace whip::cli;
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
  register_wrist(app);
  register_bench(app);
  register_results(app);
  register_animate(app);
  register_sweep(app);
  register_sensitivity(app);
}

// No option takes an empty value (`--out ""` would write nothing and say nothing): the option given one, or "".
std::string empty_value(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.empty()) return argv[i - 1];
    if (a.rfind("--", 0) == 0 && a.back() == '=') return a.substr(0, a.size() - 1);
  }
  return {};
}

int run_whip(int argc, char** argv) {
  using namespace whip::cli;
  whip::set_command_line(argc, argv);
  install_signal_handlers();  // apps/cli/signals.hpp
  try {
    CLI::App app{"whip: a human arm holding a whip, modelled as a chain of point-mass pendula", "whip"};
    app.set_version_flag("--version", version_text());
    app.require_subcommand(1);
    app.footer(std::string(exit_code_table) + "\nRun 'whip <command> --help' for a command's options.");

    register_commands(app);

    // Name an unknown or missing command (CLI11 would only say "A subcommand is required").
    std::vector<std::string> commands;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) commands.push_back(sub->get_name());
    if (argc < 2)
      return fail(exit_bad_input,
                  fmt::format("no command given: expected one of {} (run 'whip --help')", fmt::join(commands, ", ")));
    if (const std::string empty = empty_value(argc, argv); !empty.empty())
      return fail(exit_bad_input, fmt::format("{}: an empty value: expected a value (a path, a number or a list)", empty));
    const std::string first = argv[1];
    if (first == "--version" && argc > 2)
      return fail(exit_bad_input, fmt::format("--version with '{}': expected 'whip --version' alone", argv[2]));
    if (!first.empty() && first[0] == '-' && first != "-h" && first != "--help" && first != "--version")
      return fail(exit_bad_input, fmt::format("option '{}' is unknown before a command: expected a command ({}), "
                                              "--help or --version",
                                              first, fmt::join(commands, ", ")));
    if (first.empty() || first[0] != '-') {
      if (std::find(commands.begin(), commands.end(), first) == commands.end())
        return fail(exit_bad_input, unknown_command_message(first, commands));  // apps/cli/parse_errors.hpp
    }

    try {
      app.parse(argc, argv);  // the chosen subcommand's callback runs here
    } catch (const CLI::ParseError& e) {
      if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
      return fail(exit_bad_input, parse_error_message(app, e, argc, argv));
    }
    return exit_ok;
  } catch (const whip::Interrupted& e) {
    return fail(128 + e.signal(), e.what());
  } catch (const whip::InputError& e) {
    return fail(exit_bad_input, e.what());
  } catch (const whip::NumericalError& e) {
    return fail(exit_numerical, e.what());
  } catch (const whip::IoError& e) {
    return fail(exit_io, e.what());
  } catch (const whip::CheckNotMet& e) {
    return fail(exit_not_met, e.what());
  } catch (const std::system_error& e) {  // fmt::print to a standard output that fails (a full disk); a file system error
    const bool output = std::string_view(e.what()).rfind("cannot write to file", 0) == 0;
    return fail(exit_io, output ? fmt::format("cannot write standard output: {}", std::strerror(e.code().value()))
                                : std::string(e.what()));
  } catch (const std::exception& e) {
    return fail(exit_internal, fmt::format("internal error: {}", e.what()));
  } catch (...) {
    return fail(exit_internal, "internal error: unknown exception");
  }
}

}  // namespace

int main(int argc, char** argv) { return whip::cli::finish_standard_output(run_whip(argc, argv)); }
