#include "integrators/integrator.hpp"

#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/size_budget.hpp"
#include "dynamics/configuration.hpp"
#include "integrators/cvode.hpp"
#include "integrators/imex.hpp"
#include "integrators/rk4.hpp"
#include "integrators/semi_implicit_euler.hpp"
#include "integrators/symplectic.hpp"

namespace whip {

IntegratorKind parse_integrator(const std::string& name) {
  for (IntegratorKind k : {IntegratorKind::semi_implicit_euler, IntegratorKind::symplectic, IntegratorKind::rk4,
                           IntegratorKind::cvode, IntegratorKind::imex})
    if (name == to_string(k)) return k;
  throw InputError(
      fmt::format("integrator '{}' is unknown: expected semi-implicit-euler, symplectic, rk4, cvode or imex", name));
}

const char* to_string(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::semi_implicit_euler: return "semi-implicit-euler";
    case IntegratorKind::symplectic: return "symplectic";
    case IntegratorKind::rk4: return "rk4";
    case IntegratorKind::cvode: return "cvode";
    case IntegratorKind::imex: return "imex";
  }
  return "?";
}

void IntegratorOptions::validate() const {
  auto positive = [](double x, const char* what) {
    if (!std::isfinite(x) || x <= 0.0) throw InputError(fmt::format("{} = {}: expected a finite number > 0", what, x));
  };
  positive(dt, "dt");
  positive(rtol, "rtol");
  positive(atol, "atol");
  if (!(rtol < 1.0)) throw InputError(fmt::format("rtol = {}: expected a relative tolerance < 1", rtol));
  if (!(atol <= 1.0)) throw InputError(fmt::format("atol = {}: expected an absolute tolerance <= 1", atol));
  divergence.validate();
  if (!std::isfinite(max_step) || max_step < 0.0)
    throw InputError(fmt::format("max step = {}: expected a finite number >= 0", max_step));
  if (max_steps < 1) throw InputError(fmt::format("max steps = {}: expected >= 1", max_steps));
}

void DivergencePolicy::validate() const {
  if (!std::isfinite(max_velocity) || max_velocity <= 0.0)
    throw InputError(fmt::format("max velocity = {}: expected a finite number > 0", max_velocity));
  if (!(energy_tolerance >= 0.0) || !std::isfinite(energy_tolerance))
    throw InputError(fmt::format("energy tolerance = {}: expected a finite number >= 0 (0: the check is off)",
                                 energy_tolerance));
  if (!std::isfinite(balance_interval) || balance_interval < 0.0)
    throw InputError(fmt::format("energy-balance interval = {}: expected a finite number >= 0", balance_interval));
}

const char* to_string(StepCode code) {
  switch (code) {
    case StepCode::ok: return "ok";
    case StepCode::singular: return "singular";
    case StepCode::nonfinite: return "non-finite";
    case StepCode::velocity_limit: return "velocity limit";
    case StepCode::solver_failure: return "solver failure";
  }
  return "?";
}

Integrator::Integrator(System system)
    : system_(std::move(system)), q_(neutral_configuration(system_.model())), qd_(Eigen::VectorXd::Zero(system_.nv())) {}

void Integrator::reset(double t0, const VectorRef& q, const VectorRef& qd) {
  if (q.size() != q_.size() || qd.size() != qd_.size())
    throw InputError(fmt::format("initial state has sizes q:{} qd:{}: expected nq = {} and nv = {}", q.size(),
                                 qd.size(), q_.size(), qd_.size()));
  t_ = t0;
  q_ = q;
  qd_ = qd;
  work_ = work_abs_ = 0.0;
  steps_ = 0;
  system_.reset_evaluations();
  state_changed();
}

IntegratorStats Integrator::stats() const {
  IntegratorStats s;
  s.steps = steps_;
  s.evaluations = system_.evaluations();
  return s;
}

StepStatus Integrator::failure(StepCode code, double t, const std::string& what, const std::string& joint) const {
  StepStatus s;
  s.code = code;
  s.time = t;
  s.message = fmt::format("{} at t = {:.6f} s: {}", name(), t, what);
  s.joint = joint;
  return s;
}

StepStatus Integrator::singular_at(double t, int joint) const {
  const std::string& name = model().joint_names[static_cast<std::size_t>(joint)];
  return failure(StepCode::singular, t, "singular configuration at joint '" + name + "'", name);
}

StepStatus Integrator::check_state(double t, const VectorRef& q, const VectorRef& qd) const {
  // Every step's check in two vectorised reductions: |x - x| is 0 for a finite
  // x and NaN otherwise, and the maxima propagate a NaN. The failures below are
  // found again, and named, only when this test fails.
  if (q.size() == 0 || qd.size() == 0) return {};
  const double q_bad = (q.array() - q.array()).abs().maxCoeff<Eigen::PropagateNaN>();
  const double fastest = qd.cwiseAbs().maxCoeff<Eigen::PropagateNaN>();
  if (q_bad == 0.0 && fastest <= max_velocity_ && fastest - fastest == 0.0) return {};
  if (!q.allFinite() || !qd.allFinite()) return failure(StepCode::nonfinite, t, "non-finite state");
  Eigen::Index i = 0;
  const double v = qd.cwiseAbs().maxCoeff(&i);
  if (v > max_velocity_) {
    const std::string& joint = model().joint_names[static_cast<std::size_t>(i)];
    return failure(StepCode::velocity_limit, t,
                   fmt::format("|qd| = {:.3g} rad/s at joint '{}' exceeds {:.3g}", v, joint, max_velocity_), joint);
  }
  return {};
}

FixedStepIntegrator::FixedStepIntegrator(System system, double h) : Integrator(std::move(system)), h_(h) {
  if (!std::isfinite(h) || h <= 0.0) throw InputError(fmt::format("dt = {}: expected a finite number > 0", h));
}

void FixedStepIntegrator::reset(double t0, const VectorRef& q, const VectorRef& qd) {
  Integrator::reset(t0, q, qd);
  t0_ = t0;
  k_ = 0;
}

StepStatus FixedStepIntegrator::step_raw() {
  const double t = t0_ + static_cast<double>(k_) * h_;
  const double t1 = t0_ + static_cast<double>(k_ + 1) * h_;
  system_.set_interval(t, t1, 1e-9 * h_);
  StepStatus s = do_step(t, t1, h_);
  if (s.ok()) s = check_state(t1, q_, step_velocity());
  if (!s.ok()) return s;
  ++k_;
  ++steps_;
  t_ = t1;
  return s;
}

StepStatus FixedStepIntegrator::step() {
  StepStatus s = step_raw();
  sync_state();
  state_changed();
  return s;
}

StepStatus FixedStepIntegrator::advance_to(double t_out) {
  const long k_out = std::lround((t_out - t0_) / h_);
  StepStatus s;
  while (k_ < k_out && s.ok()) s = step_raw();
  sync_state();
  state_changed();
  return s;
}

std::unique_ptr<Integrator> make_integrator(const Model& model, Inputs inputs, const IntegratorOptions& options) {
  options.validate();
  System system(model, std::move(inputs));
  std::unique_ptr<Integrator> out;
  switch (options.kind) {
    case IntegratorKind::semi_implicit_euler:
      out = std::make_unique<SemiImplicitEuler>(std::move(system), options.dt, options.explicit_damping);
      break;
    case IntegratorKind::symplectic: out = std::make_unique<Symplectic>(std::move(system), options.dt); break;
    case IntegratorKind::rk4: out = std::make_unique<Rk4>(std::move(system), options.dt); break;
    case IntegratorKind::cvode: out = std::make_unique<Cvode>(std::move(system), options); break;
    case IntegratorKind::imex: out = std::make_unique<ImexDamping>(std::move(system), options.dt); break;
  }
  out->set_max_velocity(options.divergence.max_velocity);
  return out;
}

std::int64_t checked_step_count(double duration, double h) {
  const std::int64_t steps = checked_intervals(duration, h, "steps (duration / dt)", max_run_steps);
  if (steps == 0 && duration > 0.0)
    throw InputError(fmt::format("dt = {:g} is longer than the duration {:g}: expected dt <= duration", h, duration));
  return steps;
}

void check_step_budget(const Integrator& integrator, double duration) {
  if (const auto* fixed = dynamic_cast<const FixedStepIntegrator*>(&integrator)) checked_step_count(duration, fixed->h());
}

}  // namespace whip
