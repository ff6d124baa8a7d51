// What drives a simulation: applied joint torques tau(t, q, qd) and an optional
// prescribed translation of the pivot (the base of the tree).
#pragma once
#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/contact_geometry.hpp"
#include "core/spatial.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

// Writes every entry of tau (size nv, preallocated). Must not allocate.
using TorqueFn = std::function<void(double t, const VectorRef& q, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau)>;

// Prescribed pivot motion in the world. `side` picks a one-sided limit at a
// discontinuity: +1 the right limit t+, -1 the left limit t-, 0 the value at t.
class BaseMotion {
 public:
  virtual ~BaseMotion() = default;
  virtual Vec3 position(double t) const = 0;
  virtual Vec3 velocity(double t) const = 0;
  virtual Vec3 acceleration(double t, int side = 0) const = 0;
  // Times where the acceleration jumps (CVODE stop times).
  virtual std::vector<double> breakpoints() const { return {}; }
};

// The thesis's pivot excitation (section 4.1.2): eq. 4.1's A [m], t0 [s] and w [s] by default.
struct ExcitationDefaults {
  static constexpr double amplitude = 0.02, start = 1.5, width = 0.1;
};

// Eq. 4.1: p(t) = A/2 (1 - cos(2 pi (t - t0) / w)) on [t0, t0 + w], else 0,
// along `direction` (horizontal x by default). The acceleration jumps at both ends.
class PivotExcitation final : public BaseMotion {
 public:
  PivotExcitation(double amplitude, double start, double width, const Vec3& direction = Vec3::UnitX());
  Vec3 position(double t) const override;
  Vec3 velocity(double t) const override;
  Vec3 acceleration(double t, int side = 0) const override;
  std::vector<double> breakpoints() const override { return {t0_, t0_ + w_}; }
  double start() const { return t0_; }
  double end() const { return t0_ + w_; }

 private:
  bool inside(double t, int side) const;
  double A_, t0_, w_;
  Vec3 dir_;
};

struct Inputs {
  TorqueFn torque;                         // empty: no applied torque
  std::shared_ptr<const BaseMotion> base;  // null: the pivot is fixed
  std::vector<double> breakpoints;         // torque discontinuities (e.g. t0, t0 + D)
  std::shared_ptr<const ContactModel> contacts;  // null: no contacts (issue 39, docs/contacts.md)

  // The torque breakpoints and the base motion's, sorted, duplicates removed.
  std::vector<double> all_breakpoints() const;
};

}  // namespace whip
