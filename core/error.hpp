#pragma once
#include <stdexcept>
#include <string>

namespace whip {

// Invalid model or input: the message names the offending value and what was expected.
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace whip
