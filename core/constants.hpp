// Mathematical and physical constants (C++17 has no std::numbers).
#pragma once

namespace whip {

inline constexpr double pi = 3.14159265358979323846;
// The magnitude of gravity [m/s^2]: the thesis's and MuJoCo's default (world z up, g = (0, 0, -g)).
inline constexpr double standard_gravity = 9.81;

}  // namespace whip
