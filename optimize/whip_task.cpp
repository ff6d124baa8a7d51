#include "optimize/whip_task.hpp"

#include "core/constants.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include "core/error.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/kinematics.hpp"
#include "dynamics/node_posture.hpp"
#include "optimize/authors_data.hpp"
#include "optimize/closest_approach.hpp"
#include "optimize/hit.hpp"
#include "optimize/shoulder_posture.hpp"

namespace whip {
namespace {


// The arm's DOF: `arm_dof` when given (> 0), else the kind's thesis arm (2 planar, 4 spatial).
int arm_dof_of(TaskKind kind, int arm_dof = 0) {
  if (arm_dof > 0) return arm_dof;
  return kind == TaskKind::planar ? 2 : 4;
}

}  // namespace

TaskKind parse_task_kind(const std::string& name) {
  if (name == "planar") return TaskKind::planar;
  if (name == "spatial") return TaskKind::spatial;
  throw InputError(fmt::format("task '{}' is unknown: expected planar or spatial", name));
}

const char* to_string(TaskKind kind) { return kind == TaskKind::planar ? "planar" : "spatial"; }

int task_parameter_count(TaskKind kind, int arm_dof) { return 2 * arm_dof_of(kind, arm_dof) + 1; }

std::vector<std::string> task_parameter_names(TaskKind kind, int arm_dof) {
  const int n = arm_dof_of(kind, arm_dof);
  std::vector<std::string> names;
  for (const char* end : {"i", "f"})
    for (int j = 1; j <= n; ++j) names.push_back(fmt::format("phi_{}{}", j, end));
  names.emplace_back("D");
  return names;
}

void task_bounds(TaskKind kind, Eigen::VectorXd& lower, Eigen::VectorXd& upper, int arm_dof) {
  const double h = pi / 2, w = wrist_range;
  if (kind == TaskKind::planar && arm_dof_of(kind, arm_dof) == 3) {  // table 7.2 and the wrist in [-w, w]
    lower.resize(7);
    upper.resize(7);
    lower << -h, 0.0, -w, 0.0, 0.0, -w, 0.4;
    upper << 0.0, pi, w, pi, pi, w, 1.2;
  } else if (kind == TaskKind::planar) {  // table 7.2
    lower.resize(5);
    upper.resize(5);
    lower << -h, 0.0, 0.0, 0.0, 0.4;
    upper << 0.0, pi, pi, pi, 1.2;
  } else {  // table 8.1
    lower.resize(9);
    upper.resize(9);
    lower << -h, -h, -h, 0.0, 0.1 * pi, -h, -h, 0.0, 0.4;
    upper << -0.1 * pi, h, h, 0.9 * pi, pi, h, h, 0.9 * pi, 1.5;
  }
}

double full_reach(const Model& model) {
  const ModelSummary& s = model.summary;
  if (s.arm_bodies.size() < 2)
    throw InputError("the whip task needs an arm: expected arm = planar, planar-wrist or spatial");
  double reach = s.hand_offset.norm() + s.whip_length;  // each arm body's joint lies on its parent's limb axis
  for (int b : s.arm_bodies) reach += model.joint_origin[b].norm();
  return reach;
}

StiffnessMatrix parse_stiffness_matrix(const std::string& name) {
  if (name == "thesis") return StiffnessMatrix::thesis;
  if (name == "symmetric") return StiffnessMatrix::symmetric;
  throw InputError(fmt::format("stiffness matrix '{}' is unknown: expected thesis or symmetric", name));
}

const char* to_string(StiffnessMatrix kind) { return kind == StiffnessMatrix::thesis ? "thesis" : "symmetric"; }

ImpedanceGains symmetric_gains(ImpedanceGains g) {
  g.K = (0.5 * (g.K + g.K.transpose())).eval();
  g.B = (0.5 * (g.B + g.B.transpose())).eval();
  return g;
}

ImpedanceGains task_gains(TaskKind kind, int arm_dof) {
  if (kind == TaskKind::planar) return arm_dof_of(kind, arm_dof) == 3 ? ImpedanceGains::planar_wrist() : ImpedanceGains::planar();
  return ImpedanceGains::spatial();
}

TaskOptions make_task_options(const Model& model, TaskKind kind, int target_index) {
  TaskOptions o;
  o.gains = task_gains(kind, model.summary.arm_dof);
  o.target = default_target(model, kind, target_index);
  return o;
}

Vec3 default_target(const Model& model, TaskKind kind, int target_index) {
  const double reach = full_reach(model) + 0.01;
  if (kind == TaskKind::planar) return Vec3(reach, 0.0, 0.0);
  if (target_index >= first_authors_target && target_index <= last_target_index) return authors_target(target_index);
  if (target_index < 1 || target_index > 3)
    throw InputError(fmt::format("target index {} is unknown: expected 1 to {}", target_index, last_target_index));
  const double azimuth = target_index == 1 ? 0.0 : pi / 4;
  const double elevation = target_index == 3 ? pi / 4 : 0.0;
  return reach * Vec3(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                      std::sin(elevation));
}

WhipTask::WhipTask(const Model& model, TaskKind kind, TaskOptions options)
    : model_(&model),
      kind_(kind),
      options_(std::move(options)),
      space_(movement_space(kind, options_.movement, model.summary.arm_dof)),
      reach_(point_reach(model, model.tip_body, model.tip_offset)) {
  const int arm = model.summary.arm_dof;
  const bool fits = kind == TaskKind::planar ? (arm == 2 || arm == 3) : arm == 4;
  if (!fits)
    throw InputError(fmt::format("the {} task needs a {} arm: the model has {} arm DOF", to_string(kind),
                                 kind == TaskKind::planar ? "2-DOF (planar) or 3-DOF (planar-wrist)" : "4-DOF",
                                 arm));
  options_.gains.validate(arm);
  if (model.summary.ball_shoulder && options_.movement != MovementFamily::single)
    throw InputError(fmt::format("movement {} with the ball shoulder: expected movement single (its zero-torque "
                                 "rotation is one minimum-jerk turn between phi_i and phi_f)",
                                 to_string(options_.movement)));
  if (options_.accuracy == TaskAccuracy::converged) {
    if (!vector_configuration(model))
      throw InputError(fmt::format("the converged task needs hinges: the model has {} (expected hinge2 nodes and the "
                                   "angle shoulder)",
                                   joint_kinds_text(model)));
    options_.integrator = converged_integrator(model, options_.integrator);
  }
  if (options_.measures_hit()) validate(options_.hit);
  options_.integrator.validate();
  if (!(options_.duration > 0.0)) throw InputError(fmt::format("task duration {} must be > 0", options_.duration));
  checked_step_count(options_.duration, options_.integrator.dt);  // the size budget, before any run
  if (!options_.target.allFinite()) throw InputError("target holds a non-finite value: expected finite coordinates");
}

void WhipTask::check_parameters(const Eigen::VectorXd& params) const {
  space_.check(params);  // a movement may outlast T: the simulation then stops during it
}

void WhipTask::initial_state(const Eigen::VectorXd& phi_i, Eigen::VectorXd& q0) const {
  std::string why;
  if (!try_initial_state(phi_i, q0, why)) throw InputError(why);
}

bool WhipTask::try_initial_state(const Eigen::VectorXd& phi_i, Eigen::VectorXd& q0, std::string& why) const {
  const Model& m = *model_;
  const int handle = m.summary.first_whip_joint;
  const int hq = m.joint[static_cast<std::size_t>(handle)].iq;  // the handle's q (after a ball shoulder's 4)
  q0 = neutral_configuration(m);
  set_arm_posture(m, phi_i, q0);
  if (kind_ == TaskKind::planar) {
    q0[hq] = -phi_i.sum();  // handle link straight down in the world
    return true;
  }
  // Hand rotation R: the handle's link, R d in the world, straight down.
  const Mat3 R = arm_end_rotation(m, phi_i);
  return aim_handle(m, q0, R.transpose() * Vec3(0.0, 0.0, -1.0), why);
}

ImpedanceController WhipTask::controller(const Eigen::VectorXd& params) const {
  check_parameters(params);
  const double t0 = options_.activation_time;
  return ImpedanceController(*model_, options_.gains, space_.trajectory(params, t0), t0);
}

TaskInputs WhipTask::inputs(const Eigen::VectorXd& params) const {
  TaskInputs s = controlled_inputs(params);
  initial_state(params.head(model_->summary.arm_dof), s.q0);
  return s;
}

TaskInputs WhipTask::controlled_inputs(const Eigen::VectorXd& params) const {
  TaskInputs s;
  s.controller = std::make_unique<ImpedanceController>(controller(params));  // checks params
  ImpedanceController* c = s.controller.get();
  s.inputs.torque = [c](double t, const VectorRef& q, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau) {
    (*c)(t, q, qd, tau);
  };
  s.inputs.breakpoints = c->trajectory().breakpoints();  // single: {t0, t0 + D}
  s.inputs.contacts = options_.contacts;
  return s;
}

TaskEvaluation WhipTask::evaluate(const Eigen::VectorXd& params, const TaskSampleFn& sample, int sample_every) const {
  TaskInputs in = controlled_inputs(params);  // checks params
  ImpedanceController& controller = *in.controller;
  const Model& m = *model_;
  const int arm = m.summary.arm_dof;
  TaskEvaluation result;
  auto infeasible = [&result](const char* cause) {
    result.ok = false;
    result.cause = cause;
    result.failure_time = 0.0;
    return result;
  };
  if (space_.family == MovementFamily::oscillation) {  // bounds alone do not keep the posture in range
    const double over = joint_range_violation(controller.trajectory(), space_.joint_lower, space_.joint_upper, 0.0,
                                              options_.duration, 1e-3);
    if (over > 0.0) {
      result.message = fmt::format("the movement's posture leaves the joint range by {:.6f} rad", over);
      return infeasible("joint range");
    }
  }
  if (!try_initial_state(params.head(arm), in.q0, result.message)) return infeasible("initial posture");
  auto integrator = make_integrator(m, std::move(in.inputs), options_.integrator);
  RunLoop loop(*integrator, options_.integrator.divergence);

  const double h = options_.integrator.dt;
  const long steps = std::lround(options_.duration / h);
  TaskMinimum minimum(m, options_.target, h, reach_, controller, sample, sample_every);
  const OutputGrid grid = OutputGrid::steps(0.0, h, steps);
  std::optional<TipSpeedMaximum> speed;
  std::optional<NodeDistanceMinimum> hit;
  std::optional<ClosestApproach> approach;
  std::optional<ObserverPair> with_approach, with_speed, with_hit;
  RunObserver* observer = &minimum;
  if (options_.accuracy == TaskAccuracy::converged) {
    approach.emplace(m, options_.target, h, reach_);
    observer = &with_approach.emplace(*observer, *approach);
  }
  if (options_.measures_tip_speed()) {
    speed.emplace(m, h);
    observer = &with_speed.emplace(*observer, *speed);
  }
  if (options_.measures_hit()) {
    hit.emplace(m, options_.target, h, options_.hit);
    observer = &with_hit.emplace(*observer, *hit);
  }
  std::optional<GimbalWatch> gimbal;  // the angle shoulder's J1/J3 alignment
  std::optional<ObserverPair> with_gimbal;
  if (kind_ == TaskKind::spatial && !m.summary.ball_shoulder) {
    gimbal.emplace(m);
    observer = &with_gimbal.emplace(*observer, *gimbal);
  }
  const RunReport report = run(loop, in.q0, Eigen::VectorXd::Zero(m.nv), grid, *observer);
  if (!report.ok) {
    NumericalFailure failure = report.failure;
    if (gimbal) gimbal->explain(failure);
    result.ok = false;
    result.message = failure.message;
    result.cause = failure.cause;
    result.failure_time = failure.time;
    result.steps = report.outputs;
    return result;
  }
  result.steps = steps;
  result.L_star = minimum.L_star;
  result.t_star = minimum.t_star;
  result.tip_at_min = minimum.tip_at_min;
  minimum.continuous_minimum(result.L_star_continuous, result.t_star_continuous);
  if (approach) {  // converged: L* is the closest approach in continuous time
    approach->finish();
    result.L_star = result.L_star_continuous = approach->L;
    result.t_star = result.t_star_continuous = approach->t;
    result.tip_at_min = approach->tip;
  }
  if (speed) {  // only a run the divergence policy passed reaches here
    result.tip_speed_measured = true;
    result.tip_speed_max = speed->speed_max;
    result.t_tip_speed_max = speed->t_max;
  }
  if (hit) {
    result.hit_measured = true;
    result.hit = hit->hit();
    result.hit_distance = hit->distance;
    result.t_hit_distance = hit->t_min;
    result.hit_node = hit->node;
  }
  switch (options_.objective) {
    case TaskObjectiveKind::tip_speed: result.objective = -result.tip_speed_max; break;
    case TaskObjectiveKind::hit: result.objective = result.hit ? 0.0 : result.hit_distance; break;
    default: result.objective = result.L_star;
  }
  return result;
}

}  // namespace whip
