#include "optimize/task_settings.hpp"

#include <fmt/format.h>

#include "core/mjcf.hpp"

namespace whip {

namespace {

std::string matrix_text(const Eigen::MatrixXd& m) {
  std::string s = fmt::format("{}x{}", m.rows(), m.cols());
  for (Eigen::Index i = 0; i < m.rows(); ++i)
    for (Eigen::Index j = 0; j < m.cols(); ++j) s += fmt::format(" {}", m(i, j));
  return s;
}

}  // namespace

std::string model_settings_text(const Model& model) {
  MjcfOptions o;
  o.visual_geoms = false;
  return write_mjcf(model, o);
}

std::string task_settings_text(const WhipTask& task) {
  const TaskOptions& o = task.options();
  const IntegratorOptions& i = o.integrator;
  std::string s = model_settings_text(task.model());
  s += fmt::format("task {}\nt0 {}\nT {}\ntarget {} {} {}\nK {}\nB {}\n", to_string(task.kind()), o.activation_time,
                   o.duration, o.target.x(), o.target.y(), o.target.z(), matrix_text(o.gains.K), matrix_text(o.gains.B));
  s += fmt::format("integrator {} dt {} explicit_damping {} rtol {} atol {} adams {} max_step {} max_steps {} "
                   "max_velocity {}\n",
                   to_string(i.kind), i.dt, i.explicit_damping, i.rtol, i.atol, i.adams, i.max_step, i.max_steps,
                   i.max_velocity);
  if (task.space().family != MovementFamily::single) s += fmt::format("movement {}\n", to_string(task.space().family));
  return s;
}

std::string optimization_settings_text(const WhipTask& task, const OptimizerOptions& optimizer) {
  return task_settings_text(task) + fmt::format("algorithm {} seed {}\n", optimizer.algorithm, optimizer.seed);
}

}  // namespace whip
