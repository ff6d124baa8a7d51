// Timing harness for engines run head to head: a restartable controlled run
// (Stepper), ours through the integrator, and alternating median timing.
#pragma once
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "control/impedance.hpp"
#include "integrators/integrator.hpp"
#include "integrators/run_loop.hpp"
#include "optimize/whip_task.hpp"

namespace whip {

// A simulation that can restart from its initial state and take steps.
class Stepper {
 public:
  virtual ~Stepper() = default;
  virtual void restart() = 0;         // t = 0, the initial state
  virtual void run(long steps) = 0;   // that many whole steps (inputs, dynamics, update)
};

// Our engine: make_integrator(model, inputs, options) from (q0, 0), through the
// one checked run loop (integrators/run_loop.hpp) with options.divergence, as
// every run is. The task's inputs: WhipTask::inputs.
class IntegratorRun final : public Stepper {
 public:
  IntegratorRun(const Model& model, Inputs inputs, const IntegratorOptions& options, Eigen::VectorXd q0);
  void restart() override;
  void run(long steps) override;  // a failure throws NumericalError
  Integrator& integrator() { return *integrator_; }

 private:
  std::unique_ptr<Integrator> integrator_;
  RunLoop loop_;
  Eigen::VectorXd q0_;
  double h_;
  long k_ = 0;
};

// Per-step cost [us] of each stepper, the median over `rounds` rounds. In each
// round every stepper in turn runs its next `steps` steps: a run goes on from
// round to round and restarts (untimed) where the next round would pass
// `horizon` steps. Short alternating rounds keep both engines under the same
// machine load; the median drops rounds that another process interrupted.
// One untimed warm-up round first.
std::vector<double> time_alternately(const std::vector<Stepper*>& steppers, int rounds, long steps, long horizon);

// Wall time [s] of one whole evaluation (WhipTask::evaluate) of each task at
// `params`, the median over `rounds` rounds; in each round every task runs once
// in turn, so all share the machine's load (one untimed warm-up round first).
// A failed evaluation throws NumericalError. The cost of the converged task
// against the thesis's (`whip bench`).
std::vector<double> time_evaluations(const std::vector<const WhipTask*>& tasks, const Eigen::VectorXd& params,
                                     int rounds);

// ABA (forward dynamics) cost in ns per DOF at a fixed random state: the median
// of `repeats` rounds of `calls` calls.
double aba_ns_per_dof(const Model& model, int repeats, long calls);

}  // namespace whip
