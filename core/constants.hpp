// Mathematical constants (C++17 has no std::numbers).
#pragma once

namespace whip {

inline constexpr double pi = 3.14159265358979323846;

}  // namespace whip
