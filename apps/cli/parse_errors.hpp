// The one-line messages of command-line mistakes (apps/cli/main.cpp prints them, exit 2):
// an unknown command or option names the nearest known one ("did you mean"), a value that
// does not convert names the type the option expected, and each points at the command's help.
#pragma once
#include <string>
#include <vector>

namespace CLI {
class App;
class ParseError;
}  // namespace CLI

namespace whip::cli {

// The candidate nearest `word` (optimal string alignment distance: a swap of two neighbouring
// letters counts once) when it is near enough to be a slip (at most 1 edit per 3 letters, and
// at least 2), else "".
std::string nearest(const std::string& word, const std::vector<std::string>& candidates);

// "command 'optimze' is unknown: did you mean 'optimize'? (run 'whip --help' for the commands)".
std::string unknown_command_message(const std::string& command, const std::vector<std::string>& commands);

// The message for a CLI11 parse error of `whip <argv[1]> ...`: an unknown option names the nearest
// option of that command, a conversion error the expected type; every message ends in
// "(run 'whip <command> --help')".
std::string parse_error_message(CLI::App& app, const CLI::ParseError& error, int argc, char** argv);

}  // namespace whip::cli
