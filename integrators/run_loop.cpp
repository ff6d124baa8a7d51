#include "integrators/run_loop.hpp"

#include <cmath>

#include <fmt/format.h>

#include "dynamics/configuration.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/kinematics.hpp"

namespace whip {

OutputGrid OutputGrid::samples(double t0, double duration, double rate) {
  OutputGrid g;
  g.t0 = t0;
  g.period = 1.0 / rate;
  g.t_end = t0 + duration;
  g.last = static_cast<long>(std::floor(duration * rate + 1e-9));
  g.extra = std::abs(static_cast<double>(g.last) * g.period - duration) > 1e-9 * std::max(1.0, duration);
  return g;
}

OutputGrid OutputGrid::steps(double t0, double h, long steps) {
  OutputGrid g;
  g.t0 = t0;
  g.period = h;
  g.last = steps;
  g.t_end = t0 + static_cast<double>(steps) * h;
  return g;
}

RunLoop::RunLoop(Integrator& integrator, const DivergencePolicy& policy)
    : integrator_(&integrator), policy_(policy), stages_(integrator.model()) {
  policy_.validate();
  integrator.set_max_velocity(policy_.max_velocity);
  const Model& model = integrator.model();
  forward_kinematics(model, stages_, neutral_configuration(model));
  for (int i = 0; i < model.nv; ++i) {
    const Inertia& I = model.inertia[i];
    gravity_scale_ += I.mass * model.gravity.norm() * body_point(stages_, i, I.com).norm();
  }
}

const Data& RunLoop::stages() {
  const Integrator& integ = *integrator_;
  const std::uint64_t id = integ.state_id();
  if (!stages_.holds(Stage::velocity, id)) {
    position_stage(integ.model(), stages_, integ.q(), id);
    velocity_stage(integ.model(), stages_, integ.qd(), id);
  }
  return stages_;
}

bool RunLoop::start(double t0, const VectorRef& q0, const VectorRef& qd0) {
  Integrator& integ = *integrator_;
  integ.reset(t0, q0, qd0);
  failed_ = false;
  failure_ = {};
  max_balance_ = 0.0;
  last_check_ = t0;
  if (!q0.allFinite() || !qd0.allFinite()) {
    StepStatus s;
    s.code = StepCode::nonfinite;
    s.time = t0;
    s.message = fmt::format("{} at t = {:.6f} s: non-finite initial state", integ.name(), t0);
    return fail(s);
  }
  const Energy e = stage_energy(integ.model(), stages(), integ.q(), integ.state_id());
  e0_ = e.total();
  scale0_ = gravity_scale_ + e.kinetic + e.spring;
  return true;
}

bool RunLoop::fail(const StepStatus& s) {
  failed_ = true;
  failure_.message = s.message;
  failure_.time = s.time;
  failure_.joint = s.joint;
  failure_.cause = to_string(s.code);
  return false;
}

bool RunLoop::advance_to(double t_out, bool force_check) {
  if (failed_) return false;
  const StepStatus s = integrator_->advance_to(t_out);
  if (!s.ok()) return fail(s);
  const double t = integrator_->time();
  if (force_check || t - last_check_ >= policy_.balance_interval * (1.0 - 1e-9)) {
    last_check_ = t;
    return check_balance();
  }
  return true;
}

bool RunLoop::check_balance() {
  const Integrator& integ = *integrator_;
  const double t = integ.time();
  const Energy e = stage_energy(integ.model(), stages(), integ.q(), integ.state_id());
  const double r = e.total() - e0_ - integ.work();
  const double scale = scale0_ + integ.work_abs();
  if (!std::isfinite(r)) {  // a finite state of infinite energy (a huge q or qd)
    StepStatus s;
    s.code = StepCode::nonfinite;
    s.time = t;
    s.message = fmt::format("{} at t = {:.6f} s: non-finite energy", integ.name(), t);
    return fail(s);
  }
  max_balance_ = std::max(max_balance_, std::abs(r) / scale);
  if (policy_.energy_tolerance > 0.0 && !(std::abs(r) <= policy_.energy_tolerance * scale)) {
    failed_ = true;
    failure_.time = t;
    failure_.joint.clear();
    failure_.cause = "energy balance";
    failure_.message = fmt::format(
        "{} diverged at t = {:.6f} s: energy balance violated, |E - E0 - W| = {:.3g} J exceeds {} x energy scale "
        "{:.3g} J",
        integ.name(), t, std::abs(r), policy_.energy_tolerance, scale);
    return false;
  }
  return true;
}

RunReport run(RunLoop& loop, const VectorRef& q0, const VectorRef& qd0, const OutputGrid& grid, RunObserver& observer) {
  RunReport report;
  const long n = grid.count();
  const bool every = observer.records();
  bool ok = loop.start(grid.t0, q0, qd0);
  for (long j = 0; ok && j < n; ++j) {
    if (j > 0) ok = loop.advance_to(grid.time(j), every || j == n - 1);
    if (!ok) break;
    observer.observe(j, loop.integrator());
    ++report.outputs;
  }
  report.ok = !loop.failed();
  if (!report.ok) report.failure = loop.failure();
  report.max_balance = loop.max_balance();
  return report;
}

}  // namespace whip
