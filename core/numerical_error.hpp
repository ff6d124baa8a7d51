// A singular state or a diverged computation (the `whip` command exits 3).
// (Kept apart from core/error.hpp until issue 11's whip::Error hierarchy lands there.)
#pragma once
#include <stdexcept>

namespace whip {

class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace whip
