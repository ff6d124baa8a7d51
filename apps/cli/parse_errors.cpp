#include "apps/cli/parse_errors.hpp"

#include <algorithm>
#include <string_view>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>

namespace whip::cli {
namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[a.size()][b.size()];
}

// The visible long option names of a command ("--evals"), without --help.
std::vector<std::string> option_names(const CLI::App& sub) {
  std::vector<std::string> names;
  for (const CLI::Option* o : sub.get_options([](const CLI::Option* o) { return !o->get_group().empty(); }))
    for (const std::string& n : o->get_lnames())
      if (n != "help") names.push_back("--" + n);
  return names;
}

// What CLI11's type names mean, for "expected ...".
std::string expected_type(const std::string& type_name) {
  if (type_name == "INT") return "an integer";
  if (type_name == "UINT") return "a non-negative integer";
  if (type_name == "FLOAT") return "a number";
  if (type_name == "BOOLEAN") return "true or false";
  return type_name.empty() ? "another value" : fmt::format("a value of the form {}", type_name);
}

// "--evlas is unknown to 'whip optimize': did you mean --evals?" for the first unknown --option.
std::string unknown_option(const CLI::App& sub, int argc, char** argv) {
  const std::vector<std::string> names = option_names(sub);
  for (int i = 2; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0 || a == "--") continue;
    a = a.substr(0, a.find('='));
    if (a == "--help" || sub.get_option_no_throw(a) != nullptr) continue;
    const std::string near = nearest(a, names);
    return fmt::format("option '{}' is unknown to 'whip {}'{}", a, sub.get_name(),
                       near.empty() ? "" : fmt::format(": did you mean '{}'?", near));
  }
  return {};
}

// "--evals abc: expected an integer" from CLI11's "Could not convert: --evals = abc".
std::string conversion(const CLI::App& sub, const std::string& what) {
  const std::string prefix = "Could not convert: ";
  const std::size_t eq = what.find(" = ");
  if (what.rfind(prefix, 0) != 0 || eq == std::string::npos) return {};
  const std::string name = what.substr(prefix.size(), eq - prefix.size()), value = what.substr(eq + 3);
  const CLI::Option* option = sub.get_option_no_throw(name);
  const std::string type = option ? option->get_type_name() : std::string();
  return fmt::format("{} {}: expected {}", name, value, expected_type(type.substr(0, type.find(' '))));
}

}  // namespace

std::string nearest(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates)
    if (const std::size_t d = edit_distance(word, c); d < best_distance) {
      best = c;
      best_distance = d;
    }
  return best;
}

std::string unknown_command_message(const std::string& command, const std::vector<std::string>& commands) {
  const std::string near = nearest(command, commands);
  if (!near.empty())
    return fmt::format("command '{}' is unknown: did you mean '{}'? (run 'whip --help' for the commands)", command, near);
  return fmt::format("command '{}' is unknown: expected one of {} (run 'whip --help')", command,
                     fmt::join(commands, ", "));
}

std::string parse_error_message(CLI::App& app, const CLI::ParseError& error, int argc, char** argv) {
  const CLI::App* sub = nullptr;
  for (const CLI::App* s : app.get_subcommands([](CLI::App*) { return true; }))
    if (argc > 1 && s->get_name() == argv[1]) sub = s;
  if (sub == nullptr) return std::string(error.what()) + " (run 'whip --help')";
  std::string message;
  if (dynamic_cast<const CLI::ExtrasError*>(&error)) message = unknown_option(*sub, argc, argv);
  if (dynamic_cast<const CLI::ConversionError*>(&error)) message = conversion(*sub, error.what());
  if (message.empty()) message = error.what();
  return fmt::format("{} (run 'whip {} --help')", message, sub->get_name());
}

}  // namespace whip::cli
