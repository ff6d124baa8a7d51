// The one check of a number read from input (issue 32), used by every parser:
// finite; finite and > 0; finite and >= 0; finite and within [low, high].
// Each returns the value, or throws InputError with one line naming the setting,
// the value and what was expected: "duration -1: expected a finite number > 0".
// `what` names a setting, never a command-line flag (the CLI maps settings to
// its flags, apps/cli/flag_names.hpp); the CLI may pass its flag's name itself.
#pragma once
#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "core/error.hpp"

namespace whip {

inline double check_finite(double value, std::string_view what) {
  if (!std::isfinite(value)) throw InputError(fmt::format("{} {}: expected a finite number", what, value));
  return value;
}

inline double check_positive(double value, std::string_view what) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InputError(fmt::format("{} {}: expected a finite number > 0", what, value));
  return value;
}

inline double check_non_negative(double value, std::string_view what) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw InputError(fmt::format("{} {}: expected a finite number >= 0", what, value));
  return value;
}

inline double check_in_range(double value, double low, double high, std::string_view what) {
  if (!(value >= low && value <= high) || !std::isfinite(value))
    throw InputError(fmt::format("{} {}: expected a finite number in [{}, {}]", what, value, low, high));
  return value;
}

}  // namespace whip
