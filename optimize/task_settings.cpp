#include "optimize/task_settings.hpp"

#include <fmt/format.h>

#include "core/io/mjcf.hpp"
#include "core/joint_configuration.hpp"
#include "optimize/batch_search.hpp"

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
  if (mjcf_exportable(model)) {
    MjcfOptions o;
    o.visual_geoms = false;
    return write_mjcf(model, o);
  }
  // MJCF has no direction node (core/io/mjcf.cpp): the tree itself, every number in full.
  const auto v3 = [](const Vec3& v) { return fmt::format("{:.17g} {:.17g} {:.17g}", v.x(), v.y(), v.z()); };
  std::string s = "model tree\n";
  for (int i = 0; i < model.nv; ++i) {
    const Inertia& I = model.inertia[i];
    const char* type = joints::tree_name(model.joint_type[i]);
    s += fmt::format("body '{}' {} parent {} origin {} axis {} mass {:.17g} com {} inertia {} {} k {:.17g} b {:.17g}\n",
                     model.joint_names[i], type, model.parent[i], v3(model.joint_origin[i]), v3(model.axis[i]), I.mass,
                     v3(I.com), v3(I.inertia_com.diagonal()),
                     v3(Vec3(I.inertia_com(0, 1), I.inertia_com(0, 2), I.inertia_com(1, 2))), model.stiffness[i],
                     model.damping[i]);
  }
  s += fmt::format("gravity {}\ntip {} {}\n", v3(model.gravity), model.tip_body, v3(model.tip_offset));
  return s;
}

std::string integrator_settings_text(const IntegratorOptions& i) {
  return fmt::format("integrator {} dt {} explicit_damping {} rtol {} atol {} adams {} max_step {} max_steps {} "
                     "max_velocity {} energy_tolerance {} balance_interval {}\n",
                     to_string(i.kind), i.dt, i.explicit_damping, i.rtol, i.atol, i.adams, i.max_step, i.max_steps,
                     i.divergence.max_velocity, i.divergence.energy_tolerance, i.divergence.balance_interval);
}

std::string task_settings_text(const WhipTask& task) {
  const TaskOptions& o = task.options();
  std::string s = model_settings_text(task.model());
  s += fmt::format("task {}\nt0 {}\nT {}\ntarget {} {} {}\nK {}\nB {}\n", to_string(task.kind()), o.activation_time,
                   o.duration, o.target.x(), o.target.y(), o.target.z(), matrix_text(o.gains.K), matrix_text(o.gains.B));
  s += integrator_settings_text(o.integrator);
  if (task.space().family != MovementFamily::single) s += fmt::format("movement {}\n", to_string(task.space().family));
  if (o.accuracy != TaskAccuracy::thesis) s += fmt::format("accuracy {}\n", to_string(o.accuracy));
  if (o.objective != TaskObjectiveKind::L_star) s += fmt::format("objective {}\n", to_string(o.objective));
  if (o.measures_hit()) s += fmt::format("hit nodes {} radius {:.17g}\n", o.hit.nodes, o.hit.radius);
  return s;
}

std::string optimization_settings_text(const WhipTask& task, const OptimizerOptions& optimizer) {
  if (!is_batch_algorithm(optimizer.algorithm))
    return task_settings_text(task) + fmt::format("algorithm {} seed {}\n", optimizer.algorithm, optimizer.seed);
  const int population = optimizer.population > 0 ? optimizer.population
                                                   : default_population(optimizer.algorithm, task.parameter_count());
  return task_settings_text(task) +
         fmt::format("algorithm {} seed {} population {}\n", optimizer.algorithm, optimizer.seed, population);
}

}  // namespace whip
