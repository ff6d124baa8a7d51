// Issue 39 acceptance: native contacts against MuJoCo 2.2.2 on the authors'
// planar N10, N15, N20 and N25 files with capsule links (tests/data, BSD-3).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <mujoco/mujoco.h>

#include "apps/mujoco/mj_run.hpp"
#include "apps/mujoco/mj_task.hpp"
#include "contact_fixture.hpp"
#include "dynamics/contact_solver.hpp"
#include "optimize/thesis_data.hpp"

using namespace whip;

namespace {

struct FileCase {
  const char* file;
  const char* preset;
};
const FileCase planar_files[] = {{"1_2D_model_w_N10.xml", "short"},
                                 {"1_2D_model_w_N15.xml", "medium"},
                                 {"1_2D_model_w_N20.xml", "long"},
                                 {"1_2D_model_w_N25.xml", "fitted"}};

struct State {
  Eigen::VectorXd q, qd, tau;
};

// MuJoCo's qacc (our joint order) and contact count at a state, mj_forward.
int mujoco_qacc(mujoco::MjWhip& mj, const State& s, Eigen::VectorXd& qacc) {
  mj.set_state(s.q, s.qd);
  mj.set_applied(s.tau);
  mj_forward(mj.m(), mj.d());
  qacc.resize(mj.nv());
  for (int i = 0; i < mj.nv(); ++i) qacc[i] = mj.d()->qacc[mj.dof(i)];
  return mj.d()->ncon;
}

// A contact whose closest points coincide (crossing capsule axes, concentric
// spheres): its normal is round-off in MuJoCo too (_SphereSphere normalises a
// vector of length ~1e-17), so such a state has no reference.
bool degenerate(const mujoco::MjWhip& mj) {
  const mjModel* m = const_cast<mujoco::MjWhip&>(mj).m();
  for (int i = 0; i < mj.d()->ncon; ++i) {
    const mjContact& c = mj.d()->contact[i];
    if (c.dist + m->geom_size[3 * c.geom1] + m->geom_size[3 * c.geom2] < 1e-9) return true;
  }
  return false;
}

// States with contacts, from MuJoCo's runs (contacts on) at the thesis optimum
// and then at movements around it (each parameter moved by up to 5 % of its
// box): every `stride`-th step with a contact, velocities and torques as MuJoCo
// had them; degenerate states skipped (counted in `skipped`).
std::vector<State> contact_states(test::CapsuleFile& f, const char* preset, mujoco::MjWhip& mj, int count,
                                  int& skipped, int& movements) {
  std::mt19937 rng(39);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int nv = f.model.nv;
  const WhipTask task(f.model, TaskKind::planar, f.task_options(false));
  const Eigen::VectorXd optimum = thesis_optimum("planar", preset, 1).params_vector();
  const MovementSpace& box = task.space();
  const double h = mj.m()->opt.timestep;
  std::vector<State> out;
  skipped = movements = 0;
  for (int run = 0; static_cast<int>(out.size()) < count && run < 200; ++run) {
    Eigen::VectorXd params = optimum;
    if (run > 0)
      for (int j = 0; j < params.size(); ++j)
        params[j] = std::clamp(params[j] + 0.05 * (box.upper[j] - box.lower[j]) * unit(rng), box.lower[j], box.upper[j]);
    TaskInputs in = task.inputs(params);
    State s{in.q0, Eigen::VectorXd::Zero(nv), Eigen::VectorXd::Zero(nv)};
    mj_resetData(mj.m(), mj.d());
    mj.set_state(s.q, s.qd);
    ++movements;
    for (long k = 0, seen = 0; k < 30000 && static_cast<int>(out.size()) < count; ++k) {
      mj.get_state(s.q, s.qd);
      in.inputs.torque(k * h + 1e-9 * h, s.q, s.qd, s.tau);
      mj.set_applied(s.tau);
      mj_step(mj.m(), mj.d());
      if (!mj.warnings().empty()) break;
      if (mj.d()->ncon == 0 || seen++ % 7 != 0) continue;
      if (degenerate(mj)) {
        ++skipped;
        continue;
      }
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace

TEST_CASE("contact qacc equals MuJoCo 2.2.2's on 1000 contact states per file", "[mujoco][contact]") {
  for (const FileCase& c : planar_files) {
    CAPTURE(c.file);
    test::CapsuleFile f(c.file);
    mujoco::MjWhip mj(f.file, true);
    test::converge_solver(mj);
    int skipped = 0, movements = 0;
    const std::vector<State> states = contact_states(f, c.preset, mj, 1000, skipped, movements);
    REQUIRE(states.size() == 1000);
    ContactSolver solver(f.model, f.contacts);
    Data data(f.model);
    Eigen::VectorXd qacc;
    double worst = 0.0;
    int most = 0, iterations = 0;
    for (const State& s : states) {
      const int ncon = mujoco_qacc(mj, s, qacc);
      REQUIRE(solver.solve(f.model, data, s.q, s.qd, s.tau) == Status::ok);
      REQUIRE(solver.active() == ncon);
      const double rel = (solver.qacc() - qacc).lpNorm<Eigen::Infinity>() / qacc.lpNorm<Eigen::Infinity>();
      worst = std::max(worst, rel);
      most = std::max(most, ncon);
      iterations = std::max(iterations, solver.iterations());
      REQUIRE(rel <= 1e-6);
    }
    std::printf("%s: 1000 contact states from %d movements (%d degenerate skipped), up to %d contacts, "
                "max |qacc - qacc_mj| / max|qacc_mj| = %.3g, Newton <= %d\n",
                c.file, movements, skipped, most, worst, iterations);
  }
}

TEST_CASE("contact counts per step equal MuJoCo's over the first second of each thesis optimum", "[mujoco][contact]") {
  for (const FileCase& c : planar_files) {
    CAPTURE(c.file);
    test::CapsuleFile f(c.file);
    const WhipTask task(f.model, TaskKind::planar, f.task_options(true));
    TaskInputs in = task.inputs(thesis_optimum("planar", c.preset, 1).params_vector());
    const double h = task.options().integrator.dt;
    mujoco::MujocoRun run(mujoco::MjWhip(f.file, true), h, in.q0, in.inputs.torque);
    auto ours = make_integrator(f.model, in.inputs, task.options().integrator);
    ours->reset(0.0, in.q0, Eigen::VectorXd::Zero(f.model.nv));
    int steps_with_contact = 0, most = 0;
    for (long k = 0; k < 10000; ++k) {
      run.step();
      REQUIRE(ours->advance_to((k + 1) * h).ok());
      const int n = ours->system().contacts()->active();
      CAPTURE(k);
      REQUIRE(n == run.mj().d()->ncon);
      steps_with_contact += n > 0;
      most = std::max(most, n);
    }
    std::printf("%s: first second, %d of 10000 steps with contacts (up to %d), counts equal on every step\n", c.file,
                steps_with_contact, most);
  }
}

TEST_CASE("L* with native contacts equals MuJoCo's at the four thesis optima", "[mujoco][contact]") {
  for (const FileCase& c : planar_files) {
    CAPTURE(c.file);
    test::CapsuleFile f(c.file);
    const Eigen::VectorXd params = thesis_optimum("planar", c.preset, 1).params_vector();
    const WhipTask task(f.model, TaskKind::planar, f.task_options(true));
    const TaskEvaluation ours = task.evaluate(params);
    const mujoco::FileTaskEvaluation mj = mujoco::evaluate_on_file(task, params, f.file, true);
    const TaskEvaluation off = WhipTask(f.model, TaskKind::planar, f.task_options(false)).evaluate(params);
    CAPTURE(ours.message, ours.L_star, mj.L_star, off.L_star);
    REQUIRE(ours.ok);
    std::printf("%s: L* native contacts %.6f, MuJoCo contacts %.6f (diff %.2e m), contacts off %.6f\n", c.file,
                ours.L_star, mj.L_star, ours.L_star - mj.L_star, off.L_star);
    REQUIRE(std::abs(ours.L_star - mj.L_star) <= 1e-4);
  }
}
