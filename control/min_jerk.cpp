#include "control/min_jerk.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/checked_number.hpp"
#include "core/error.hpp"

namespace whip {

double min_jerk_position(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 1.0;
  return u * u * u * (10.0 + u * (-15.0 + 6.0 * u));
}

double min_jerk_velocity(double u) {
  if (u <= 0.0 || u >= 1.0) return 0.0;
  const double w = u * (1.0 - u);
  return 30.0 * w * w;
}

ZeroTorqueTrajectory::ZeroTorqueTrajectory(Eigen::VectorXd initial, std::vector<Submovement> submovements,
                                           std::vector<WindowedOscillation> oscillations)
    : initial_(std::move(initial)), submovements_(std::move(submovements)), oscillations_(std::move(oscillations)) {
  for (const Submovement& s : submovements_) {
    if (s.displacement.size() != initial_.size())
      throw InputError(fmt::format("submovement has {} coordinates: expected {}", s.displacement.size(), initial_.size()));
    check_positive(s.duration, "submovement duration D =");
    if (!std::isfinite(s.start)) throw InputError(fmt::format("submovement start = {}: expected a finite time", s.start));
  }
  for (const WindowedOscillation& o : oscillations_) {
    if (o.amplitude.size() != initial_.size())
      throw InputError(fmt::format("oscillation has {} amplitudes: expected {}", o.amplitude.size(), initial_.size()));
    check_positive(o.duration, "oscillation window =");
    if (!std::isfinite(o.start) || !std::isfinite(o.frequency) || !std::isfinite(o.phase) || !o.amplitude.allFinite())
      throw InputError("an oscillation parameter is not finite: expected finite numbers");
  }
}

ZeroTorqueTrajectory ZeroTorqueTrajectory::discrete(const Eigen::VectorXd& initial, const Eigen::VectorXd& final,
                                                    double t0, double duration) {
  return ZeroTorqueTrajectory(initial, {Submovement{final - initial, t0, duration}});
}

void ZeroTorqueTrajectory::evaluate(double t, Eigen::Ref<Eigen::VectorXd> phi,
                                    Eigen::Ref<Eigen::VectorXd> phid) const {
  phi = initial_;
  phid.setZero();
  for (const Submovement& s : submovements_) {
    const double u = (t - s.start) / s.duration;
    phi += min_jerk_position(u) * s.displacement;
    phid += (min_jerk_velocity(u) / s.duration) * s.displacement;
  }
  for (const WindowedOscillation& o : oscillations_) o.accumulate(t, phi, phid);
}

std::vector<double> ZeroTorqueTrajectory::breakpoints() const {
  std::vector<double> times;
  for (const Submovement& s : submovements_) {
    times.push_back(s.start);
    times.push_back(s.start + s.duration);
  }
  for (const WindowedOscillation& o : oscillations_) {
    times.push_back(o.start);
    times.push_back(o.start + o.duration);
  }
  return times;
}

}  // namespace whip
