// Numeric command-line options parsed by parse_number / parse_integer, so a bad
// value gets one line naming the option and what was expected (not CLI11's text).
#pragma once
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "apps/cli/list_parse.hpp"

namespace whip::cli {

// "(default V)" for a help text, V read from the library's option struct
// (issue 32: the CLI copies no default), e.g. default_note(IntegratorOptions{}.dt).
template <class T>
std::string default_note(const T& value) {
  return fmt::format("(default {})", value);
}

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
