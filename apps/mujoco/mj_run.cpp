#include "apps/mujoco/mj_run.hpp"

namespace whip::mujoco {
namespace {

MjcfOptions run_options(double h, const std::optional<Vec3>& target) {
  MjcfOptions o;
  o.timestep = h;
  o.target = target;
  o.visual_geoms = false;  // MuJoCo's cheapest form of the model
  return o;
}

}  // namespace

MujocoRun::MujocoRun(const Model& model, double h, Eigen::VectorXd q0, TorqueFn torque, std::optional<Vec3> target,
                     bool exact_inertia)
    : mj_(model, run_options(h, target), exact_inertia), h_(h), q0_(std::move(q0)), q_(model.nq), qd_(model.nv),
      tau_(Eigen::VectorXd::Zero(model.nv)), torque_(std::move(torque)) {
  mj_.set_energy_flag(false);
  restart();
}

MujocoRun::MujocoRun(MjWhip mj, double h, Eigen::VectorXd q0, TorqueFn torque)
    : mj_(std::move(mj)), h_(h), q0_(std::move(q0)), q_(mj_.nq()), qd_(mj_.nv()), tau_(Eigen::VectorXd::Zero(mj_.nv())),
      torque_(std::move(torque)) {
  mj_.m()->opt.timestep = h;
  mj_.m()->opt.integrator = mjINT_EULER;
  mj_.set_energy_flag(false);
  restart();
}

void MujocoRun::restart() {
  mj_resetData(mj_.m(), mj_.d());
  mj_.set_state(q0_, Eigen::VectorXd::Zero(mj_.nv()));
  mj_.set_applied(tau_.setZero());
  k_ = 0;
}

void MujocoRun::step() {
  if (torque_) {
    mj_.get_state(q_, qd_);
    torque_(static_cast<double>(k_) * h_ + 1e-9 * h_, q_, qd_, tau_);
    mj_.set_applied(tau_);
  }
  mj_step(mj_.m(), mj_.d());
  ++k_;
}

void MujocoRun::run(long steps) {
  for (long i = 0; i < steps; ++i) step();
}

}  // namespace whip::mujoco
