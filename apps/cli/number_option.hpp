// Numeric command-line options parsed by parse_number / parse_integer, so a bad
// value gets one line naming the option and what was expected (not CLI11's text).
#pragma once
#include <string>

#include <CLI/CLI.hpp>

#include "apps/cli/list_parse.hpp"

namespace whip::cli {

// `out` is a double or a std::optional<double>; `name` must outlive the app (a literal).
template <class T>
CLI::Option* add_number_option(CLI::App& app, const char* name, T& out, const std::string& help) {
  return app
      .add_option_function<std::string>(
          name, [&out, name](const std::string& v) { out = parse_number(v, name); }, help)
      ->type_name("X");
}

template <class T>
CLI::Option* add_integer_option(CLI::App& app, const char* name, T& out, const std::string& help) {
  return app
      .add_option_function<std::string>(
          name, [&out, name](const std::string& v) { out = parse_integer(v, name); }, help)
      ->type_name("N");
}

}  // namespace whip::cli
