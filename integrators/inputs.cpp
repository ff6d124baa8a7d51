#include "integrators/inputs.hpp"

#include "core/constants.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"

namespace whip {

PivotExcitation::PivotExcitation(double amplitude, double start, double width, const Vec3& direction)
    : A_(amplitude), t0_(start), w_(width), dir_(direction) {
  if (!(std::abs(amplitude) <= 1e3))
    throw InputError(fmt::format("amplitude = {}: expected a finite number |A| <= 1000 m", amplitude));
  if (!std::isfinite(start) || start < 0.0)
    throw InputError(fmt::format("start = {}: expected a finite time >= 0", start));
  if (!std::isfinite(width) || width <= 0.0)
    throw InputError(fmt::format("width = {}: expected a finite number > 0", width));
  if (!direction.allFinite() || std::abs(direction.norm() - 1.0) > 1e-12)
    throw InputError("excitation direction: expected a unit vector");
}

bool PivotExcitation::inside(double t, int side) const {
  const double t1 = t0_ + w_;
  if (t < t0_ || t > t1) return false;
  if (t == t0_ && side < 0) return false;
  if (t == t1 && side > 0) return false;
  return true;
}

Vec3 PivotExcitation::position(double t) const {
  if (!inside(t, 0)) return Vec3::Zero();
  const double k = 2.0 * pi / w_;
  return dir_ * (0.5 * A_ * (1.0 - std::cos(k * (t - t0_))));
}

Vec3 PivotExcitation::velocity(double t) const {
  if (!inside(t, 0)) return Vec3::Zero();
  const double k = 2.0 * pi / w_;
  return dir_ * (0.5 * A_ * k * std::sin(k * (t - t0_)));
}

Vec3 PivotExcitation::acceleration(double t, int side) const {
  if (!inside(t, side)) return Vec3::Zero();
  const double k = 2.0 * pi / w_;
  return dir_ * (0.5 * A_ * k * k * std::cos(k * (t - t0_)));
}

std::vector<double> Inputs::all_breakpoints() const {
  std::vector<double> out = breakpoints;
  if (base) {
    const std::vector<double> b = base->breakpoints();
    out.insert(out.end(), b.begin(), b.end());
  }
  for (double t : out)
    if (!std::isfinite(t)) throw InputError(fmt::format("breakpoint = {}: expected a finite time", t));
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace whip
