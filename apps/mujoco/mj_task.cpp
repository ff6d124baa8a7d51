#include "apps/mujoco/mj_task.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/model_file.hpp"
#include "core/io/provenance.hpp"

namespace whip::mujoco {

StepMinimum run_step_minimum(MujocoRun& run, const Vec3& target, long steps, double h,
                             const std::function<void(long, const Vec3&)>& each) {
  StepMinimum s;
  for (long j = 0; j <= steps; ++j) {
    if (j < steps)
      run.step();  // site_xpos is now the tip of state j (mj_step's kinematics precede its update)
    else
      mj_kinematics(run.mj().m(), run.mj().d());
    const Vec3 tip = run.mj().tip();
    const double d = (tip - target).norm();
    if (j == 0 || d < s.L_star) {
      s.L_star = d;
      s.t_star = static_cast<double>(j) * h;
    }
    s.contacts_max = std::max(s.contacts_max, run.mj().d()->ncon);
    if (each) each(j, tip);
  }
  const std::string w = run.mj().warnings();
  if (!w.empty()) throw NumericalError(fmt::format("MuJoCo flagged {}", w));
  return s;
}

FileTaskEvaluation evaluate_on_file(const WhipTask& task, const Eigen::VectorXd& params, const MjcfFile& file,
                                    bool contacts) {
  MjWhip mj(file, contacts);
  if (mj.nv() != task.model().nv)
    throw InputError(fmt::format("'{}' has {} joints in the task's order: expected {}", file.path, mj.nv(),
                                 task.model().nv));
  FileTaskEvaluation e;
  e.h = mj.m()->opt.timestep;
  e.contacts = contacts;
  e.steps = std::lround(task.options().duration / e.h);
  TaskInputs in = task.inputs(params);
  MujocoRun run(std::move(mj), e.h, in.q0, in.inputs.torque);
  const StepMinimum s = run_step_minimum(run, task.options().target, e.steps, e.h);
  e.L_star = s.L_star;
  e.t_star = s.t_star;
  e.contacts_max = s.contacts_max;
  return e;
}

TaskEvaluation file_task_evaluation(const WhipTask& task, const Eigen::VectorXd& params, const MjcfFile& file) {
  TaskEvaluation e;
  try {
    const FileTaskEvaluation f = evaluate_on_file(task, params, file);
    e.L_star = e.L_star_continuous = e.objective = f.L_star;
    e.t_star = e.t_star_continuous = f.t_star;
    e.steps = f.steps;
  } catch (const NumericalError& x) {
    e.ok = false;
    e.message = x.what();
    e.cause = "MuJoCo";
  }
  return e;
}

std::string file_engine_settings(const MjcfFile& file) {
  return fmt::format("engine mujoco {}, the file as it is (contacts on)\nengine file {} settings hash {}\n", version(),
                     file.path, settings_hash(read_model_text(file.path)));
}

}  // namespace whip::mujoco
