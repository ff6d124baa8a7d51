#include "apps/mujoco/mj_crosscheck.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "apps/mujoco/mj_run.hpp"
#include "apps/mujoco/mj_task.hpp"
#include "core/error.hpp"
#include "core/ball_joint.hpp"
#include "dynamics/aba.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/crba.hpp"
#include "dynamics/energy.hpp"
#include "integrators/simulation.hpp"

namespace whip::mujoco {
namespace {


// max_i |a_i - b_i| / max_i |b_i|
template <class A, class B>
double rel_err(const A& ours, const B& ref) {
  const double scale = ref.cwiseAbs().maxCoeff();
  const double diff = (ours - ref).cwiseAbs().maxCoeff();
  return scale > 0.0 ? diff / scale : diff;
}

double condition(const Eigen::MatrixXd& M) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M, Eigen::EigenvaluesOnly);
  const double lo = es.eigenvalues().minCoeff(), hi = es.eigenvalues().maxCoeff();
  return lo > 0.0 ? hi / lo : std::numeric_limits<double>::infinity();
}

// The configuration entry of body i: its hinge angle in [-range, range], or at a ball joint's first body its
// rotation's vector, each entry in [-range, range] (hinge models draw exactly as before the ball joint).
void draw_configuration(const Model& model, int i, double range, std::mt19937_64& rng,
                        std::uniform_real_distribution<double>& u, Eigen::VectorXd& q) {
  const Joint& j = model.joint[static_cast<std::size_t>(i)];
  if (j.nq == 1) q[j.iq] = range * u(rng);
  if (j.nq != 4) return;
  const double x = range * u(rng), y = range * u(rng), z = range * u(rng);
  q.segment<4>(j.iq) = rotation_quaternion(rotation_exp(Vec3(x, y, z)));
}

void check_warnings(MjWhip& mj) {
  const std::string w = mj.warnings();
  if (!w.empty()) throw NumericalError(fmt::format("MuJoCo flagged {}", w));
}

}  // namespace

void StateDraw::validate() const {
  if (states < 1) throw InputError(fmt::format("states = {}: expected >= 1", states));
  for (double x : {q_range, qd_range, tau_range})
    if (!std::isfinite(x) || x < 0.0) throw InputError(fmt::format("state range {}: expected a finite number >= 0", x));
  if (!(max_cond >= 1.0)) throw InputError(fmt::format("max cond(M) = {}: expected >= 1", max_cond));
}

DynamicsCheck check_dynamics(const Model& model, const StateDraw& draw) {
  draw.validate();
  MjcfOptions o;
  o.visual_geoms = false;
  MjWhip mj(model, o);
  mj.set_energy_flag(true);
  Data data(model);
  std::mt19937_64 rng(draw.seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = model.nv;
  Eigen::VectorXd q(model.nq), qd(n), tau(n), qacc(n);
  Eigen::MatrixXd M_ours, M_mj;
  DynamicsCheck c;
  const int max_draws = 1000 * draw.states;
  while (c.states < draw.states) {
    if (c.draws >= max_draws)
      throw InputError(fmt::format("{} of {} random states had cond(M) <= {:g}: expected {}; narrow the ranges",
                                   c.states, c.draws, draw.max_cond, draw.states));
    ++c.draws;
    q = neutral_configuration(model);
    for (int i = 0; i < n; ++i) {
      draw_configuration(model, i, draw.q_range, rng, u, q);
      qd[i] = draw.qd_range * u(rng);
      tau[i] = draw.tau_range * u(rng);
    }
    M_ours = crba(model, data, q);
    const double cond = condition(M_ours);
    if (!(cond <= draw.max_cond)) continue;
    if (aba(model, data, q, qd, tau) != Status::ok) continue;
    ++c.states;
    c.max_cond = std::max(c.max_cond, cond);
    mj.set_state(q, qd);
    mj.set_applied(tau);
    mj_forward(mj.m(), mj.d());
    for (int i = 0; i < n; ++i) qacc[i] = mj.d()->qacc[mj.dof(i)];
    mj.full_mass_matrix(M_mj);
    const double qacc_err = rel_err(data.qdd, qacc);
    if (qacc_err > c.qacc_max_rel_err) {
      c.qacc_max_rel_err = qacc_err;
      c.qacc_worst_cond = cond;
    }
    c.mass_matrix_max_rel_err = std::max(c.mass_matrix_max_rel_err, rel_err(M_ours, M_mj));
    const Energy e = energy(model, data, q, qd);
    const Eigen::Vector2d ours(e.kinetic, e.gravity + e.spring), ref(mj.d()->energy[1], mj.d()->energy[0]);
    c.energy_max_rel_err = std::max(c.energy_max_rel_err, rel_err(ours, ref));
  }
  check_warnings(mj);
  return c;
}

ReleaseCheck check_release(const Model& model, const Eigen::VectorXd& q0, double duration, double h,
                           long sample_every) {
  const long steps = std::lround(duration / h);
  if (q0.size() != model.nq) throw InputError(fmt::format("q0 has {} values: expected {}", q0.size(), model.nq));
  if (sample_every < 1 || steps < sample_every || steps % sample_every != 0 || std::abs(steps * h - duration) > 1e-9 * h)
    throw InputError(fmt::format("duration {} s at h = {:g} and a sample every {} steps: expected whole samples",
                                 duration, h, sample_every));
  // Ours: the simulator, sampled every `sample_every` steps.
  IntegratorOptions io;
  io.dt = h;
  Simulator sim(model, Inputs{}, io);
  SimulationOptions so;
  so.duration = duration;
  so.sample_rate = 1.0 / (h * static_cast<double>(sample_every));
  const SimulationResult r = sim.run(q0, Eigen::VectorXd::Zero(model.nv), so);
  if (!r.ok()) r.failure->raise();
  const Trajectory& tr = r.trajectory;

  // MuJoCo: mj_step's energy and site positions belong to the state before the step.
  MujocoRun run(model, h, q0);
  MjWhip& mj = run.mj();
  mj.set_energy_flag(true);
  const long one_second = std::lround(1.0 / h);
  ReleaseCheck c;
  Eigen::Vector3d tip_1s = Eigen::Vector3d::Constant(std::nan(""));
  for (long k = 0; k <= steps; ++k) {
    if (k < steps) {
      run.step();
    } else {
      mj_forward(mj.m(), mj.d());  // the end state's own kinematics and energy
    }
    if (k % sample_every == 0) c.energy_mujoco.push_back(mj.d()->energy[0] + mj.d()->energy[1]);
    if (k == one_second) tip_1s = mj.tip();
  }
  check_warnings(mj);
  const auto rows = static_cast<std::size_t>(tr.rows);
  if (c.energy_mujoco.size() != rows)
    throw std::runtime_error(fmt::format("release samples: {} ours, {} MuJoCo", rows, c.energy_mujoco.size()));
  double diff = 0.0, scale = 0.0;
  for (int row = 0; row < tr.rows; ++row) {
    c.t.push_back(tr.t(row));
    c.energy_ours.push_back(tr.total_energy(row));
    const double e_mj = c.energy_mujoco[static_cast<std::size_t>(row)];
    diff = std::max(diff, std::abs(tr.total_energy(row) - e_mj));
    scale = std::max(scale, std::abs(e_mj));
  }
  c.samples = tr.rows;
  c.energy_max_rel_err = diff / scale;
  c.E0 = c.energy_ours.front();
  c.drift_ours = (c.energy_ours.back() - c.E0) / std::abs(c.E0);
  c.drift_mujoco = (c.energy_mujoco.back() - c.energy_mujoco.front()) / std::abs(c.energy_mujoco.front());
  const auto tip_at = [&](int row) { return Eigen::Vector3d(tr.samples.block<1, 3>(row, tr.col_tip()).transpose()); };
  if (steps >= one_second && one_second % sample_every == 0)
    c.tip_diff_1s_m = (tip_at(static_cast<int>(one_second / sample_every)) - tip_1s).norm();
  else
    c.tip_diff_1s_m = std::nan("");
  c.tip_diff_end_m = (tip_at(tr.rows - 1) - mj.tip()).norm();
  Eigen::VectorXd q_mj, qd_mj;
  mj.get_state(q_mj, qd_mj);
  c.q_diff_end_rad = (tr.samples.block(tr.rows - 1, tr.col_q(0), 1, model.nq).transpose() - q_mj).cwiseAbs().maxCoeff();
  return c;
}

TaskCheck check_task(const WhipTask& task, const Eigen::VectorXd& params, const MjcfFile* file) {
  const IntegratorOptions& io = task.options().integrator;
  if (io.kind != IntegratorKind::semi_implicit_euler || io.explicit_damping)
    throw InputError(fmt::format("integrator {}: the cross-check runs semi-implicit-euler (MuJoCo's Euler, implicit "
                                 "damping) only",
                                 to_string(io.kind)));
  const Model& m = task.model();
  const double h = io.dt;
  const long steps = std::lround(task.options().duration / h), one_second = std::lround(1.0 / h);
  const Vec3& target = task.options().target;

  // Ours: the task's own evaluation; tips at 1 s and at the end from its samples.
  Vec3 ours_1s = Vec3::Constant(std::nan("")), ours_end = Vec3::Zero();
  long k = 0;
  const TaskEvaluation e = task.evaluate(params, [&](const TaskSample& s) {
    const Vec3 tip = point_position(m, s.q, m.tip_body, m.tip_offset);
    if (k == one_second) ours_1s = tip;
    ours_end = tip;
    ++k;
  });
  if (!e.ok) throw NumericalError(fmt::format("our run failed: {}", e.message));

  // MuJoCo: the same controller and initial state; L* over the states k = 0..steps.
  TaskInputs setup = task.inputs(params);
  MujocoRun run = file ? MujocoRun(MjWhip(*file), h, setup.q0, setup.inputs.torque)
                      : MujocoRun(m, h, setup.q0, setup.inputs.torque, target);
  TaskCheck c;
  c.steps = steps;
  c.L_star_ours = e.L_star;
  c.t_star_ours = e.t_star;
  Vec3 mj_1s = Vec3::Constant(std::nan(""));
  const StepMinimum s = run_step_minimum(run, target, steps, h, [&](long j, const Vec3& tip) {
    if (j == one_second) mj_1s = tip;
    if (j == steps) c.tip_diff_end_m = (tip - ours_end).norm();
  });
  c.L_star_mujoco = s.L_star;
  c.t_star_mujoco = s.t_star;
  c.tip_diff_1s_m = (ours_1s - mj_1s).norm();
  return c;
}

}  // namespace whip::mujoco
