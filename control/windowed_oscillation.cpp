#include "control/windowed_oscillation.hpp"

#include <cmath>

#include "core/constants.hpp"

namespace whip {
namespace {
}

double oscillation_window(double u) {
  if (u <= 0.0 || u >= 1.0) return 0.0;
  const double s = std::sin(pi * u);
  return s * s;
}

double oscillation_window_rate(double u) {
  if (u <= 0.0 || u >= 1.0) return 0.0;
  return pi * std::sin(2.0 * pi * u);
}

void WindowedOscillation::accumulate(double t, Eigen::Ref<Eigen::VectorXd> phi, Eigen::Ref<Eigen::VectorXd> phid) const {
  const double u = (t - start) / duration;
  if (u <= 0.0 || u >= 1.0) return;  // w = w' = 0: nothing to add
  const double arg = 2.0 * pi * frequency * (t - start) + phase;
  const double w = oscillation_window(u), wd = oscillation_window_rate(u) / duration;
  const double s = std::sin(arg), c = std::cos(arg);
  phi += (w * s) * amplitude;
  phid += (wd * s + w * 2.0 * pi * frequency * c) * amplitude;
}

}  // namespace whip
