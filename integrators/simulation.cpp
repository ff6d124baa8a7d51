#include "integrators/simulation.hpp"

#include <chrono>
#include <cmath>
#include <ostream>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/size_budget.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/energy.hpp"
#include "dynamics/jacobian.hpp"

namespace whip {

void SimulationOptions::validate() const {
  if (!std::isfinite(t0)) throw InputError(fmt::format("start time = {}: expected a finite number", t0));
  if (!std::isfinite(duration) || duration < 0.0)
    throw InputError(fmt::format("duration = {}: expected a finite number >= 0", duration));
  if (!std::isfinite(sample_rate) || sample_rate <= 0.0)
    throw InputError(fmt::format("sample rate = {}: expected a finite number > 0", sample_rate));
  if (std::isnan(energy_tolerance)) throw InputError("energy tolerance = nan: expected a number");
}

void write_csv(std::ostream& out, const Trajectory& tr) {
  out << "t";
  for (int i = 0; i < tr.nq; ++i)
    out << ',' << (static_cast<std::size_t>(i) < tr.q_names.size() ? tr.q_names[i] : fmt::format("q{}", i + 1));
  for (int i = 0; i < tr.nv; ++i) out << ",qd" << i + 1;
  out << ",kinetic,gravity,spring,total,tip_x,tip_y,tip_z\n";
  for (int r = 0; r < tr.rows; ++r) {
    for (int c = 0; c < tr.cols(); ++c) out << (c ? "," : "") << fmt::format("{:.17g}", tr.samples(r, c));
    out << '\n';
  }
}

Simulator::Simulator(const Model& model, Inputs inputs, const IntegratorOptions& options)
    : model_(&model), base_(inputs.base), integrator_(make_integrator(model, std::move(inputs), options)), data_(model) {
  forward_kinematics(model, data_, neutral_configuration(model));
  for (int i = 0; i < model.nv; ++i) {
    const Inertia& I = model.inertia[i];
    gravity_scale_ += I.mass * model.gravity.norm() * body_point(data_, i, I.com).norm();
  }
}

SimulationResult Simulator::run(const VectorRef& q0, const VectorRef& qd0, const SimulationOptions& opt) {
  opt.validate();
  check_step_budget(*integrator_, opt.duration);  // the size budget (core/size_budget.hpp), before any allocation
  check_memory(checked_intervals(opt.duration, 1.0 / opt.sample_rate, "samples (duration / sample period)", max_samples) + 2,
               8 + model_->nq + model_->nv, sizeof(double), "the trajectory");
  const auto start = std::chrono::steady_clock::now();
  const Model& model = *model_;
  const int n = model.nv;
  const double period = 1.0 / opt.sample_rate;
  const long last = static_cast<long>(std::floor(opt.duration * opt.sample_rate + 1e-9));
  const bool extra = std::abs(static_cast<double>(last) * period - opt.duration) > 1e-9 * std::max(1.0, opt.duration);
  const double mass = total_mass(model);

  SimulationResult res;
  Trajectory& tr = res.trajectory;
  tr.nv = n;
  tr.nq = model.nq;
  tr.q_names = configuration_names(model);
  tr.samples.resize(last + 1 + (extra ? 1 : 0), tr.cols());
  Integrator& integ = *integrator_;
  integ.reset(opt.t0, q0, qd0);

  double e0 = 0.0, scale0 = 0.0;
  auto fail = [&](SimulationStatus status, double t, const std::string& message) {
    res.status = status;
    res.failure_time = t;
    res.message = message;
  };
  for (long j = 0; j <= last + (extra ? 1 : 0); ++j) {
    const double target = j <= last ? opt.t0 + static_cast<double>(j) * period : opt.t0 + opt.duration;
    const StepStatus s = integ.advance_to(target);
    if (!s.ok()) {
      fail(s.code == StepCode::singular         ? SimulationStatus::singular
           : s.code == StepCode::solver_failure ? SimulationStatus::solver_failure
                                                : SimulationStatus::diverged,
           s.time, s.message);
      break;
    }
    const double t = integ.time();
    const Eigen::VectorXd& q = integ.q();
    const Eigen::VectorXd& qd = integ.qd();
    if (!q.allFinite() || !qd.allFinite()) {
      fail(SimulationStatus::diverged, t, fmt::format("{} at t = {:.6f} s: non-finite state", integ.name(), t));
      break;
    }
    // Energy balance in the pivot's frame.
    const Energy rel = energy(model, data_, q, qd);
    if (j == 0) {
      e0 = rel.total();
      scale0 = gravity_scale_ + rel.kinetic + rel.spring;
    }
    const double r = rel.total() - e0 - integ.work();
    const double scale = scale0 + integ.work_abs();
    res.max_balance = std::max(res.max_balance, std::abs(r) / scale);
    if (opt.energy_tolerance > 0.0 && !(std::abs(r) <= opt.energy_tolerance * scale)) {
      fail(SimulationStatus::diverged, t,
           fmt::format("{} diverged at t = {:.6f} s: energy balance violated, |E - E0 - W| = {:.3g} J exceeds {} x "
                       "energy scale {:.3g} J",
                       integ.name(), t, std::abs(r), opt.energy_tolerance, scale));
      break;
    }
    // The inertial record.
    const Vec3 pb = base_ ? base_->position(t) : Vec3::Zero();
    const Vec3 vb = base_ ? base_->velocity(t) : Vec3::Zero();
    const Energy e = base_ ? energy(model, data_, q, qd, vb) : rel;
    const double gravity = e.gravity - mass * model.gravity.dot(pb);
    auto row = tr.samples.row(tr.rows);
    row(0) = t;
    row.segment(1, tr.nq) = q.transpose();
    row.segment(1 + tr.nq, n) = qd.transpose();
    row(tr.col_kinetic()) = e.kinetic;
    row(tr.col_gravity()) = gravity;
    row(tr.col_spring()) = e.spring;
    row(tr.col_total()) = e.kinetic + gravity + e.spring;
    row.segment<3>(tr.col_tip()) = (pb + tip_position(model, data_)).transpose();
    ++tr.rows;
  }
  tr.samples.conservativeResize(tr.rows, tr.cols());
  res.stats = integ.stats();
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace whip
