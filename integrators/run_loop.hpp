// The one checked run loop. Every simulation in the library (the Simulator, the
// whip task, the timing harness, the work-precision runs, and our side of the
// MuJoCo comparison) advances its integrator through a RunLoop. The RunLoop
// applies the one DivergencePolicy (integrator.hpp; docs/conventions.md):
//   - after every step, the integrator's own checks: a non-finite state,
//     |qd_i| > max_velocity, a singular ABA pivot, a failed Newton or CVODE solve;
//   - the energy balance, at every output of an observer that records
//     (RunObserver::records), else at outputs at least balance_interval
//     apart, and always at the last output. It is measured in the pivot's frame:
//       r(t) = E_rel(t) - E_rel(t0) - int_t0^t P dt,  P = tau.qd - qd^T B qd - a_base . P_rel,
//     where E_rel is the energy with the pivot velocity removed. The term
//     -a_base . P_rel is the power of the base motion's inertial force, so the
//     work done by every input is counted. The run diverges when |r| > energy_tolerance * S,
//     with the energy scale
//       S = sum_i m_i |g| |c_i(q = 0)| + T(t0) + V_spring(t0) + int |P| dt.
//     A healthy scheme keeps |r|/S far below 1e-2, its energy error. An unstable
//     one drives |r|/S towards 1: the explicit-damping ablation dissipates ~1e6 W
//     while its energy stays finite. The default 0.05 separates the two.
// A failure is reported as a NumericalFailure (core/error.hpp) naming the time,
// the joint when known, and the cause. Nothing here allocates per step.
#pragma once
#include <Eigen/Core>

#include "core/data.hpp"
#include "core/error.hpp"
#include "dynamics/energy.hpp"
#include "integrators/integrator.hpp"

namespace whip {

// The output times of a run: t0 + j * period for j = 0..last, then t_end when
// it is not on that grid.
struct OutputGrid {
  double t0 = 0.0, period = 1.0, t_end = 0.0;
  long last = 0;
  bool extra = false;
  // Samples at `rate` Hz over `duration` from t0, and at the end.
  static OutputGrid samples(double t0, double duration, double rate);
  // Every step of h: k = 0..steps.
  static OutputGrid steps(double t0, double h, long steps);
  long count() const { return last + 1 + (extra ? 1 : 0); }
  double time(long j) const { return j <= last ? t0 + static_cast<double>(j) * period : t_end; }
};

// What a run observes at each output: the integrator's state after it.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void observe(long j, const Integrator& state) = 0;
  // True for an observer that keeps a record of every output (the Simulator's
  // samples): the balance is then checked at each, so no recorded sample lies
  // past a violated balance.
  virtual bool records() const { return false; }
};

class RunLoop {
 public:
  RunLoop(Integrator& integrator, const DivergencePolicy& policy);
  // Resets the integrator to (t0, q0, qd0) and checks the initial state.
  bool start(double t0, const VectorRef& q0, const VectorRef& qd0);
  // Advances to t_out and applies the policy; false once the run has failed.
  // `check_balance`: check the energy balance here whatever the interval.
  bool advance_to(double t_out, bool check_balance = false);
  bool failed() const { return failed_; }
  const NumericalFailure& failure() const { return failure_; }
  double max_balance() const { return max_balance_; }  // max |r| / S over the checks so far
  Integrator& integrator() { return *integrator_; }
  const Integrator& integrator() const { return *integrator_; }
  // The kinematic stages of the integrator's current state (core/data.hpp):
  // position then velocity, the pivot at rest, stamped with the integrator's
  // state_id and filled at most once per state: the balance check and every
  // observer (the recorder's energies and tip) read the same.
  const Data& stages();
  std::uint64_t state() const { return integrator_->state_id(); }

 private:
  bool fail(const StepStatus& s);
  bool check_balance();
  Integrator* integrator_;
  DivergencePolicy policy_;
  Data stages_;
  double gravity_scale_ = 0.0, e0_ = 0.0, scale0_ = 0.0, last_check_ = 0.0, max_balance_ = 0.0;
  bool failed_ = false;
  NumericalFailure failure_;
};

struct RunReport {
  bool ok = true;
  NumericalFailure failure;  // when not ok
  long outputs = 0;          // outputs observed
  double max_balance = 0.0;
};

// The run: start at (grid.t0, q0, qd0), then every output of `grid`, each
// observed (j = 0 is the initial state); it stops at the first failure.
RunReport run(RunLoop& loop, const VectorRef& q0, const VectorRef& qd0, const OutputGrid& grid, RunObserver& observer);

}  // namespace whip
