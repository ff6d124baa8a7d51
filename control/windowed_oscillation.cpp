#include "control/windowed_oscillation.hpp"

#include <cmath>

namespace whip {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

double oscillation_window(double u) {
  if (u <= 0.0 || u >= 1.0) return 0.0;
  const double s = std::sin(kPi * u);
  return s * s;
}

double oscillation_window_rate(double u) {
  if (u <= 0.0 || u >= 1.0) return 0.0;
  return kPi * std::sin(2.0 * kPi * u);
}

void WindowedOscillation::accumulate(double t, Eigen::Ref<Eigen::VectorXd> phi, Eigen::Ref<Eigen::VectorXd> phid) const {
  const double u = (t - start) / duration;
  if (u <= 0.0 || u >= 1.0) return;  // w = w' = 0: nothing to add
  const double arg = 2.0 * kPi * frequency * (t - start) + phase;
  const double w = oscillation_window(u), wd = oscillation_window_rate(u) / duration;
  const double s = std::sin(arg), c = std::cos(arg);
  phi += (w * s) * amplitude;
  phid += (wd * s + w * 2.0 * kPi * frequency * c) * amplitude;
}

}  // namespace whip
