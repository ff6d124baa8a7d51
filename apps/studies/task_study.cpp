#include "apps/studies/task_study.hpp"

#include <chrono>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "apps/studies/evaluation_log.hpp"
#include "core/error.hpp"
#include "dynamics/kinematics.hpp"
#include "optimize/task_objective.hpp"

namespace whip::studies {
namespace {

// The trajectory CSV of evaluate_task.
class TrajectoryCsv {
 public:
  TrajectoryCsv(const std::string& path, const Model& model) : out_(path), model_(&model), data_(model) {
    if (!out_) throw InputError(fmt::format("trajectory file '{}' cannot be written: expected a writable path", path));
    const int arm = model.summary.arm_dof;
    out_ << "t";
    for (int j = 0; j < arm; ++j) out_ << ",theta_" << j + 1;
    for (int j = 0; j < arm; ++j) out_ << ",phi_" << j + 1;
    for (int j = 0; j < arm; ++j) out_ << ",tau_" << j + 1;
    out_ << ",elbow_x,elbow_y,elbow_z,hand_x,hand_y,hand_z";
    for (int k = 0; k < model.summary.whip_nodes; ++k) out_ << fmt::format(",node{0}_x,node{0}_y,node{0}_z", k + 1);
    out_ << ",tip_x,tip_y,tip_z\n";
  }
  void write(const TaskSample& s) {
    const Model& m = *model_;
    const int arm = m.summary.arm_dof;
    forward_kinematics(m, data_, s.q);
    out_ << fmt::format("{:.6f}", s.t);
    for (int j = 0; j < arm; ++j) out_ << fmt::format(",{:.12g}", s.q[j]);
    for (int j = 0; j < arm; ++j) out_ << fmt::format(",{:.12g}", s.phi[j]);
    for (int j = 0; j < arm; ++j) out_ << fmt::format(",{:.12g}", s.tau[j]);
    const int fore = m.summary.arm_bodies[1];
    point(data_.world_position[fore]);  // the elbow joint
    point(body_point(data_, fore, m.summary.hand_offset));
    for (int body : m.summary.node_bodies) point(body_point(data_, body, m.inertia[body].com));
    point(tip_position(m, data_));
    out_ << "\n";
  }

 private:
  void point(const Vec3& p) { out_ << fmt::format(",{:.12g},{:.12g},{:.12g}", p.x(), p.y(), p.z()); }

  std::ofstream out_;
  const Model* model_;
  Data data_;
};

}  // namespace

ModelConfig preset_task_model(const std::string& name, TaskKind kind) {
  ModelConfig c = preset(name);
  c.description = fmt::format("preset '{}': {}", name, c.description);
  c.arm = kind == TaskKind::planar ? ArmKind::planar : ArmKind::spatial;
  if (kind == TaskKind::spatial && !c.whip.spatial) {
    c.whip.spatial = true;
    if (c.whip.node_radius == 0.0) c.whip.node_radius = default_spatial_node_radius;
  }
  c.whip.validate();
  return c;
}

ModelConfig fitted_task_model(TaskKind kind) { return preset_task_model("fitted", kind); }

ImpedanceGains task_gains(TaskKind kind) {
  return kind == TaskKind::planar ? ImpedanceGains::planar() : ImpedanceGains::spatial();
}

TaskSetup make_task(const TaskSetupOptions& o) {
  TaskSetup r;
  r.model_description = o.model.description;
  r.model = std::make_unique<Model>(o.model.build());
  if (!(o.duration > 0.0) || !std::isfinite(o.duration))
    throw InputError(fmt::format("duration {}: expected a finite time > 0", o.duration));
  if (!(o.activation_time >= 0.0) || !std::isfinite(o.activation_time))
    throw InputError(fmt::format("activation time {}: expected a finite time >= 0", o.activation_time));
  TaskOptions to;
  to.duration = o.duration;
  to.activation_time = o.activation_time;
  to.integrator = o.integrator;
  to.gains = task_gains(o.kind);
  to.target = o.target ? *o.target : default_target(*r.model, o.kind, o.target_index);
  r.task = std::make_unique<WhipTask>(*r.model, o.kind, to);
  return r;
}

TaskSetup make_preset_task(TaskSetupOptions base, TaskKind kind, const std::string& preset, int target_index) {
  base.kind = kind;
  base.model = preset_task_model(preset, kind);
  base.target.reset();
  base.target_index = target_index;
  return make_task(base);
}

TaskRun evaluate_task(const WhipTask& task, const Eigen::VectorXd& params, const std::string& trajectory_csv,
                      double trajectory_rate) {
  std::unique_ptr<TrajectoryCsv> csv;
  TaskSampleFn sample;
  int every = 1;
  if (!trajectory_csv.empty()) {
    if (!(trajectory_rate > 0.0)) throw InputError(fmt::format("trajectory rate {}: expected > 0", trajectory_rate));
    csv = std::make_unique<TrajectoryCsv>(trajectory_csv, task.model());
    every = std::max(1, static_cast<int>(std::lround(1.0 / (trajectory_rate * task.options().integrator.dt))));
    sample = [&csv](const TaskSample& s) { csv->write(s); };
  }
  const auto start = std::chrono::steady_clock::now();
  TaskRun run;
  run.evaluation = task.evaluate(params, sample, every);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

TaskOptimization optimize_task(const WhipTask& task, const OptimizerOptions& options, const std::string& out_dir,
                               const std::function<void(int, double)>& progress) {
  options.validate();
  const TaskKind kind = task.kind();
  const std::vector<std::string> names = task_parameter_names(kind);
  std::unique_ptr<EvaluationLogWriter> log;
  if (!out_dir.empty()) log = std::make_unique<EvaluationLogWriter>(out_dir, names);
  Eigen::VectorXd lower, upper;
  task_bounds(kind, lower, upper);
  TaskOptimization r;
  double best = failed_evaluation_penalty;
  const EvaluationCallback on_evaluation = [&](const EvaluationRecord& rec) {
    if (!rec.ok) ++r.failed;
    best = std::min(best, rec.value);
    if (log) log->append(rec);
    if (progress) progress(rec.index, best);
  };
  r.result = minimize(task_objective(task), lower, upper, {}, options, on_evaluation);
  r.best = task.evaluate(r.result.best_params);
  if (log) write_best_json(out_dir, r.result.best_value, r.result.best_params, names);
  return r;
}

}  // namespace whip::studies
