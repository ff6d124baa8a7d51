// The common integrator interface. An integrator owns the state (t, q, qd),
// starts from reset() and advances it with advance_to(t_out): fixed-step schemes
// take steps of h to the grid time t0 + k h nearest t_out (time is always k h,
// never an accumulated sum); CVODE integrates adaptively and interpolates.
// Along the way it accumulates W = int P dt and int |P| dt of the input power
// P (System::input_power), for the simulator's energy-balance check.
#pragma once
#include <cstdint>
#include <cmath>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "integrators/system.hpp"

namespace whip {

// The one divergence policy of every run (integrators/run_loop.hpp applies it):
//   - a non-finite state, or |qd_i| > max_velocity, after any step;
//   - the energy balance |r| > energy_tolerance * S (see run_loop.hpp), checked at
//     every recorded sample, else at outputs at least balance_interval apart, and
//     at the run's last output.
// A singular pivot or a failed solve is always a failure.
struct DivergencePolicy {
  double max_velocity = 1e6;       // rad/s
  double energy_tolerance = 0.05;  // 0 disables the energy-balance check; >= 0
  double balance_interval = 0.01;  // s
  void validate() const;           // throws InputError naming the value
};

enum class IntegratorKind { semi_implicit_euler, symplectic, rk4, cvode, imex };

// "semi-implicit-euler", "symplectic", "rk4", "cvode", "imex" (integrators/imex.hpp: ARS(2,3,3),
// the dampers implicit); throws InputError on others.
IntegratorKind parse_integrator(const std::string& name);
const char* to_string(IntegratorKind kind);

struct IntegratorOptions {
  IntegratorKind kind = IntegratorKind::semi_implicit_euler;
  double dt = 1e-4;               // fixed step h
  bool explicit_damping = false;  // semi-implicit Euler ablation: damping not implicit
  // CVODE.
  double rtol = 1e-8, atol = 1e-10;
  bool adams = false;             // Adams-Moulton instead of BDF
  double max_step = 0.0;          // 0: unlimited
  long max_steps = 10000000;      // per output interval
  // All: when a run diverges (integrators/run_loop.hpp; docs/conventions.md).
  // (Models with direction nodes: the symplectic scheme refuses them, InputError.)
  DivergencePolicy divergence;
  void validate() const;          // throws InputError naming the value
};

enum class StepCode { ok, singular, nonfinite, velocity_limit, solver_failure };

// A step's outcome, inside the integrators layer; a run loop turns a failure
// into the NumericalFailure (core/error.hpp) that other layers see.
struct StepStatus {
  StepCode code = StepCode::ok;
  double time = 0.0;   // where it failed
  std::string message;  // filled on failure only, names the time
  std::string joint;    // the joint at fault, when known
  bool ok() const { return code == StepCode::ok; }
};
const char* to_string(StepCode code);  // "ok", "singular", "non-finite", "velocity limit", "solver failure"

struct IntegratorStats {
  long steps = 0;
  long evaluations = 0;     // dynamics evaluations (ABA calls; VI residuals)
  long newton_iterations = 0;
  long factorizations = 0;  // Newton matrix factorizations (symplectic)
  long chart_recentrings = 0;  // CVODE's direction-node chart re-centred (integrators/direction_chart.hpp)
};

class Integrator {
 public:
  explicit Integrator(System system);
  virtual ~Integrator() = default;
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  virtual const char* name() const = 0;
  virtual bool fixed_step() const = 0;
  // Starts a run: state, work integrals and statistics are reset.
  virtual void reset(double t0, const VectorRef& q, const VectorRef& qd);
  virtual StepStatus advance_to(double t_out) = 0;

  double time() const { return t_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }
  double work() const { return work_; }
  double work_abs() const { return work_abs_; }
  // Names the current state (t, q, qd): it changes whenever the state does
  // (reset, advance_to, step), so Data stages stamped with it (core/data.hpp)
  // are never read for another state.
  std::uint64_t state_id() const { return state_id_; }
  virtual IntegratorStats stats() const;
  System& system() { return system_; }
  const Model& model() const { return system_.model(); }
  void set_max_velocity(double v) { max_velocity_ = v; }

 protected:
  StepStatus failure(StepCode code, double t, const std::string& what, const std::string& joint = {}) const;
  // A singular pivot at joint index `joint` (ABA's Data::singular_joint).
  StepStatus singular_at(double t, int joint) const;
  // Non-finite or too fast qd at t: the failure, else ok.
  StepStatus check_state(double t, const VectorRef& q, const VectorRef& qd) const;
  void state_changed() { ++state_id_; }
  void add_work(double h, double power) { add_work(h, power, std::abs(power)); }
  void add_work(double h, double power, double power_abs) {
    work_ += h * power;
    work_abs_ += h * power_abs;
  }

  System system_;
  double max_velocity_ = 1e6;
  double t_ = 0.0;
  Eigen::VectorXd q_, qd_;
  double work_ = 0.0, work_abs_ = 0.0;
  long steps_ = 0;
  std::uint64_t state_id_ = 0;
};

// Steps of h on the grid t = t0 + k h. Subclasses implement one step from
// (t_k, q_, qd_) to t_{k+1}.
class FixedStepIntegrator : public Integrator {
 public:
  FixedStepIntegrator(System system, double h);
  bool fixed_step() const override { return true; }
  void reset(double t0, const VectorRef& q, const VectorRef& qd) override;
  StepStatus advance_to(double t_out) override;
  // One step; time() becomes t0 + (k + 1) h.
  StepStatus step();
  double h() const { return h_; }
  long step_index() const { return k_; }

 protected:
  // Advance the state from t = t0 + k h to t_next = t0 + (k + 1) h.
  virtual StepStatus do_step(double t, double t_next, double h) = 0;
  // The velocity checked after each step (a scheme may keep qd_ lazily).
  virtual const Eigen::VectorXd& step_velocity() const { return qd_; }
  // Makes qd_ current after a run of steps.
  virtual void sync_state() {}

  double h_;
  double t0_ = 0.0;
  long k_ = 0;

 private:
  StepStatus step_raw();
};

std::unique_ptr<Integrator> make_integrator(const Model& model, Inputs inputs, const IntegratorOptions& options);

// The size budget of a run (core/size_budget.hpp), checked before it starts:
// the number of steps of h in `duration`, at most max_run_steps, and at least
// one when duration > 0 (h > duration is refused). Throws InputError naming both.
std::int64_t checked_step_count(double duration, double h);
// checked_step_count for a fixed-step integrator (CVODE chooses its own steps).
void check_step_budget(const Integrator& integrator, double duration);

}  // namespace whip
