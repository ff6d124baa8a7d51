#include "apps/studies/wrist_study.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/data.hpp"
#include "core/error.hpp"
#include "dynamics/kinematics.hpp"

namespace whip::studies {

ModelConfig wrist_task_model(const std::string& preset, const ArmSpec& arm) {
  ModelConfig c = preset_task_model(preset, TaskKind::planar);
  c.arm = ArmKind::planar_wrist;
  c.arm_spec = arm;
  return c;
}

ArmSpec welded_hand(const ArmSpec& arm) {
  ArmSpec w = arm;
  const double mf = arm.fore_mass, mh = arm.hand_mass, m = mf + mh;
  const double cf = arm.fore_com, ch = arm.fore_length + arm.hand_com;  // from the elbow
  const double c = (mf * cf + mh * ch) / m;
  const double transfer = mf * (c - cf) * (c - cf) + mh * (ch - c) * (ch - c);  // parallel axes, about x and y
  w.fore_mass = m;
  w.fore_length = arm.fore_length + arm.hand_length;
  w.fore_com = c;
  w.fore_inertia = arm.fore_inertia + arm.hand_inertia + Vec3(transfer, transfer, 0.0);
  return w;
}

HandSpeedShare hand_speed_share(const WhipTask& task, const Eigen::VectorXd& params) {
  const Model& m = task.model();
  const ModelSummary& s = m.summary;
  HandSpeedShare r;
  r.evaluation = task.evaluate(params);
  if (!r.evaluation.ok) throw InputError(fmt::format("the movement failed: {}", r.evaluation.message));
  const double h = task.options().integrator.dt;
  const long k_star = std::lround(r.evaluation.t_star / h);
  Eigen::VectorXd q, qd;
  task.evaluate(params, [&](const TaskSample& x) {
    if (std::lround(x.t / h) == k_star) {
      q = x.q;
      qd = x.qd;
    }
  });
  Data data(m);
  forward_kinematics(m, data, q);
  const Vec3 p = body_point(data, s.arm_bodies.back(), s.hand_offset);
  std::vector<Vec3> part;
  Vec3 v = Vec3::Zero();
  for (int j = 0; j < s.arm_dof; ++j) {
    const Vec3 axis = data.world_rotation[j] * motion_axis(m, data, j);
    part.push_back(axis.cross(p - data.world_position[j]) * qd[j]);
    v += part.back();
  }
  r.hand_speed = v.norm();
  for (const Vec3& vj : part) {
    r.share.push_back(r.hand_speed > 0.0 ? vj.dot(v) / v.squaredNorm() : 0.0);
    r.joint_speed.push_back(vj.norm());
  }
  r.q_arm = q.head(s.arm_dof);
  r.qd_arm = qd.head(s.arm_dof);
  return r;
}

namespace {

// L* of `config` at `params` with the planar task's defaults and `gains` (empty K: the arm's own).
TaskEvaluation run(const TaskSetupOptions& base, const ModelConfig& config, const Eigen::VectorXd& params,
                   const ImpedanceGains* gains, double* max_wrist) {
  const Model model = config.build();
  TaskOptions o = make_task_options(model, TaskKind::planar);
  o.integrator = base.integrator;
  o.duration = base.duration;
  o.activation_time = base.activation_time;
  if (gains) o.gains = *gains;
  const WhipTask task(model, TaskKind::planar, o);
  if (!max_wrist) return task.evaluate(params);
  *max_wrist = 0.0;
  return task.evaluate(params, [max_wrist](const TaskSample& s) { *max_wrist = std::max(*max_wrist, std::abs(s.q[2])); });
}

}  // namespace

LockedWrist locked_wrist(const TaskSetupOptions& base, const std::string& preset, const ArmSpec& arm,
                         const std::vector<double>& stiffness, const Eigen::VectorXd& planar_single) {
  LockedWrist r;
  ModelConfig welded = preset_task_model(preset, TaskKind::planar);
  welded.arm_spec = welded_hand(arm);
  const TaskEvaluation w = run(base, welded, planar_single, nullptr, nullptr);
  if (!w.ok) throw InputError(fmt::format("the welded-hand arm's movement failed: {}", w.message));
  r.L_star_welded = w.L_star;
  const ModelConfig wrist = wrist_task_model(preset, arm);
  const Eigen::VectorXd params = with_wrist(planar_single);
  for (double k : stiffness) {
    const ImpedanceGains gains = ImpedanceGains::planar_wrist(k);
    LockedWristRow row;
    row.stiffness = k;
    const TaskEvaluation e = run(base, wrist, params, &gains, &row.max_wrist_angle);
    row.ok = e.ok;
    row.message = e.message;
    row.L_star = e.L_star;
    r.rows.push_back(row);
  }
  return r;
}

}  // namespace whip::studies
