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
#include "dynamics/kinematics.hpp"
#include "integrators/run_loop.hpp"

namespace whip {

void SimulationOptions::validate() const {
  if (!std::isfinite(t0)) throw InputError(fmt::format("start time = {}: expected a finite number", t0));
  if (!std::isfinite(duration) || duration < 0.0)
    throw InputError(fmt::format("duration = {}: expected a finite number >= 0", duration));
  if (!std::isfinite(sample_rate) || sample_rate <= 0.0)
    throw InputError(fmt::format("sample rate = {}: expected a finite number > 0", sample_rate));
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
    : model_(&model), base_(inputs.base), integrator_(make_integrator(model, std::move(inputs), options)),
      policy_(options.divergence) {}

namespace {

// The sampled record: inertial energies (the pivot's velocity and height
// included) and the tip in the world, read from the run loop's stages (the
// balance check at this sample filled them already).
class TrajectoryRecorder final : public RunObserver {
 public:
  TrajectoryRecorder(const Model& model, const BaseMotion* base, RunLoop& loop, Trajectory& trajectory)
      : model_(model), base_(base), loop_(loop), tr_(trajectory), mass_(total_mass(model)) {}
  void observe(long /*j*/, const Integrator& integ) override {
    const double t = integ.time();
    const Eigen::VectorXd& q = integ.q();
    const Eigen::VectorXd& qd = integ.qd();
    const Data& stages = loop_.stages();
    const std::uint64_t id = integ.state_id();
    Energy e = stage_energy(model_, stages, q, id);  // the pivot at rest
    const Vec3 pb = base_ ? base_->position(t) : Vec3::Zero();
    if (base_) {  // the inertial frame: T = T_rel + v_b . P_rel + M |v_b|^2 / 2
      const Vec3 vb = base_->velocity(t);
      e.kinetic += vb.dot(stage_linear_momentum(model_, stages, id)) + 0.5 * mass_ * vb.squaredNorm();
    }
    const double gravity = e.gravity - mass_ * model_.gravity.dot(pb);
    auto row = tr_.samples.row(tr_.rows);
    row(0) = t;
    row.segment(1, tr_.nq) = q.transpose();
    row.segment(1 + tr_.nq, tr_.nv) = qd.transpose();
    row(tr_.col_kinetic()) = e.kinetic;
    row(tr_.col_gravity()) = gravity;
    row(tr_.col_spring()) = e.spring;
    row(tr_.col_total()) = e.kinetic + gravity + e.spring;
    row.segment<3>(tr_.col_tip()) = (pb + tip_position(model_, stages)).transpose();
    ++tr_.rows;
  }
  bool records() const override { return true; }

 private:
  const Model& model_;
  const BaseMotion* base_;
  RunLoop& loop_;
  Trajectory& tr_;
  double mass_;
};

}  // namespace

namespace {

void check_initial(const VectorRef& v, const char* what) {
  for (Eigen::Index i = 0; i < v.size(); ++i)
    if (!(std::abs(v[i]) <= max_state_value))
      throw InputError(fmt::format("initial {} holds {} at entry {}: expected finite numbers |x| <= {:g}", what, v[i],
                                   i + 1, max_state_value));
}

}  // namespace

SimulationResult Simulator::run(const VectorRef& q0, const VectorRef& qd0, const SimulationOptions& opt) {
  opt.validate();
  check_initial(q0, "configuration q");
  check_initial(qd0, "velocity qd");
  check_step_budget(*integrator_, opt.duration);  // the size budget (core/size_budget.hpp), before any allocation
  check_memory(checked_samples(opt.duration, opt.sample_rate, "samples (duration x sample rate)", max_samples) + 2,
               8 + model_->nq + model_->nv, sizeof(double), "the trajectory");
  const auto start = std::chrono::steady_clock::now();
  const Model& model = *model_;
  const OutputGrid grid = OutputGrid::samples(opt.t0, opt.duration, opt.sample_rate);

  SimulationResult res;
  Trajectory& tr = res.trajectory;
  tr.nv = model.nv;
  tr.nq = model.nq;
  tr.q_names = configuration_names(model);
  tr.samples.resize(grid.count(), tr.cols());
  RunLoop loop(*integrator_, policy_);
  TrajectoryRecorder recorder(model, base_.get(), loop, tr);
  const RunReport report = whip::run(loop, q0, qd0, grid, recorder);
  if (!report.ok) res.failure = report.failure;
  res.max_balance = report.max_balance;
  tr.samples.conservativeResize(tr.rows, tr.cols());
  res.stats = integrator_->stats();
  res.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace whip
