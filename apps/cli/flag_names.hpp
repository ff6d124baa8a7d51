// Library messages name quantities ("duration 0: expected a finite time > 0");
// the command line names its options. with_flags() runs a library call and
// re-throws an InputError whose message starts with one of the quantities with
// the option named instead ("--duration 0: expected ...").
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"

namespace whip::cli {

// (quantity, option) pairs, tried in order: put a longer quantity before a
// shorter one it starts with ("reference step" before "step").
using FlagNames = std::vector<std::pair<std::string, std::string>>;

// The message with a leading quantity replaced by its option (unchanged when none matches).
std::string name_flag(const std::string& message, const FlagNames& flags);

template <class F>
auto with_flags(const FlagNames& flags, F&& call) -> decltype(call()) {
  try {
    return call();
  } catch (const InputError& e) {
    throw InputError(name_flag(e.what(), flags));
  }
}

}  // namespace whip::cli
