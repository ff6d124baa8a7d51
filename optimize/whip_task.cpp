#include "optimize/whip_task.hpp"

#include "core/constants.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/kinematics.hpp"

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
  if (target_index < 1 || target_index > 3)
    throw InputError(fmt::format("target index {} is unknown: expected 1, 2 or 3", target_index));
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
  const int arm = m.summary.arm_dof;
  const int handle = m.summary.first_whip_joint;
  q0 = neutral_configuration(m);
  q0.head(arm) = phi_i;
  if (kind_ == TaskKind::planar) {
    q0[handle] = -phi_i.sum();  // handle link straight down in the world
    return true;
  }
  // Hand rotation R; the node pair's link direction is R Rx(a) R_{-y}(b) (0,0,-1)
  // = R (sin b, cos b sin a, -cos b cos a). Solve it equal to (0, 0, -1).
  Mat3 R = Mat3::Identity();
  for (int j = m.summary.arm_bodies.back(); j >= 0; j = m.parent[j]) R = axis_rotation(m.axis[j], q0[j]) * R;
  const Vec3 d = R.transpose() * Vec3(0.0, 0.0, -1.0);
  if (m.summary.direction_nodes) {  // the handle's d is that direction; every later node continues it (d = a)
    if (1.0 - d.z() <= Model::singular_direction) {
      why = "phi_i points the forearm straight up, so the straight-down handle is at the direction node's "
            "singular state (theta = pi): expected an initial posture away from it";
      return false;
    }
    q0.segment<3>(m.joint[handle].iq) = d;
    return true;
  }
  const double cos_b = std::hypot(d.y(), d.z());
  if (cos_b < 1e-9) {
    why = fmt::format("phi_i puts the straight-down handle at the two-hinge singularity (beta = {:+.6f}): "
                      "expected an initial posture away from it",
                      std::asin(std::clamp(d.x(), -1.0, 1.0)));
    return false;
  }
  q0[handle] = std::atan2(d.y(), -d.z());
  q0[handle + 1] = std::atan2(d.x(), cos_b);  // beta in (-pi/2, pi/2)
  return true;
}

ImpedanceController WhipTask::controller(const Eigen::VectorXd& params) const {
  check_parameters(params);
  const double t0 = options_.activation_time;
  return ImpedanceController(*model_, options_.gains, space_.trajectory(params, t0), t0);
}

void WhipTask::continuous_minimum(TaskEvaluation& result, const std::array<Eigen::VectorXd, 5>& around, long k_min,
                                  long captured_after) const {
  // around[j] is the state of step k_min - 2 + j: valid for a step >= 0 and,
  // after the minimum, once captured. Between two steps the tip follows the
  // Lagrange cubic through the four steps around the interval.
  const Model& m = *model_;
  const double h = options_.integrator.dt;
  auto valid = [&](int j) { return k_min - 2 + j >= 0 && (j <= 2 || j - 2 <= captured_after); };
  std::array<Vec3, 5> tip;
  for (int j = 0; j < 5; ++j)
    if (valid(j)) tip[static_cast<std::size_t>(j)] = point_position(m, around[static_cast<std::size_t>(j)], m.tip_body, m.tip_offset);
  result.L_star_continuous = result.L_star;
  result.t_star_continuous = result.t_star;
  constexpr int samples = 256;
  for (int a : {0, 1}) {  // points a..a+3; the interval [k_min - 1 + a, k_min + a]
    if (!valid(a) || !valid(a + 3)) continue;
    const Vec3 &p0 = tip[static_cast<std::size_t>(a)], &p1 = tip[static_cast<std::size_t>(a + 1)],
               &p2 = tip[static_cast<std::size_t>(a + 2)], &p3 = tip[static_cast<std::size_t>(a + 3)];
    for (int i = 1; i < samples; ++i) {
      const double x = static_cast<double>(i) / samples;  // nodes at -1, 0, 1, 2
      const double l0 = -x * (x - 1) * (x - 2) / 6, l1 = (x + 1) * (x - 1) * (x - 2) / 2,
                   l2 = -(x + 1) * x * (x - 2) / 2, l3 = (x + 1) * x * (x - 1) / 6;
      const double d = (l0 * p0 + l1 * p1 + l2 * p2 + l3 * p3 - options_.target).norm();
      if (d < result.L_star_continuous) {
        result.L_star_continuous = d;
        result.t_star_continuous = (static_cast<double>(k_min - 1 + a) + x) * h;
      }
    }
  }
}

TaskEvaluation WhipTask::evaluate(const Eigen::VectorXd& params, const TaskSampleFn& sample, int sample_every) const {
  ImpedanceController controller = this->controller(params);  // checks params
  const Model& m = *model_;
  const int arm = m.summary.arm_dof;
  const Eigen::VectorXd phi_i = params.head(arm);
  TaskEvaluation result;
  if (space_.family == MovementFamily::oscillation) {  // bounds alone do not keep the posture in range
    const double over = joint_range_violation(controller.trajectory(), space_.joint_lower, space_.joint_upper, 0.0,
                                              options_.duration, 1e-3);
    if (over > 0.0) {
      result.ok = false;
      result.message = fmt::format("the movement's posture leaves the joint range by {:.6f} rad", over);
      return result;
    }
  }
  Inputs inputs;
  inputs.torque = [&controller](double t, const VectorRef& q, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> tau) {
    controller(t, q, qd, tau);
  };
  inputs.breakpoints = controller.trajectory().breakpoints();  // single: {t0, t0 + D}
  auto integrator = make_integrator(m, std::move(inputs), options_.integrator);

  Eigen::VectorXd q0, qd0 = Eigen::VectorXd::Zero(m.nv);  // q0: size nq
  if (!try_initial_state(phi_i, q0, result.message)) {
    result.ok = false;
    return result;
  }
  integrator->reset(0.0, q0, qd0);

  const double h = options_.integrator.dt;
  const long steps = std::lround(options_.duration / h);
  const Vec3& target = options_.target;
  // The tip moves at most sum_j reach_j |dq_j| between states, so a step whose
  // distance provably exceeds L* skips the exact tip (same result, less trig).
  // That bound holds for joint angles only: with direction nodes (nq != nv)
  // every step's tip is computed.
  const bool can_skip = m.nq == m.nv;
  Eigen::VectorXd q_exact = integrator->q();
  double distance_exact = 0.0;
  // States k-2..k+2 around the step minimum, for L_star_continuous.
  std::array<Eigen::VectorXd, 3> ring;  // the last three states, ring[k % 3]
  for (auto& v : ring) v = integrator->q();
  std::array<Eigen::VectorXd, 5> around;
  for (auto& v : around) v = integrator->q();
  long k_min = 0, captured_after = 0;  // states after k_min captured so far (0..2)
  auto remember = [&](long k) {
    ring[static_cast<std::size_t>(k % 3)] = integrator->q();
    if (k == k_min) {
      for (long j = 0; j < 3; ++j) around[static_cast<std::size_t>(j)] = ring[static_cast<std::size_t>(std::max(0L, k - 2 + j) % 3)];
      captured_after = 0;
    } else if (k > k_min && captured_after < 2) {
      around[static_cast<std::size_t>(3 + captured_after)] = integrator->q();
      ++captured_after;
    }
  };
  auto consider = [&](long k) {
    const VectorRef q = integrator->q();
    if (k > 0 && can_skip) {
      const double moved = reach_.dot((q - q_exact).cwiseAbs());
      if (distance_exact - moved > result.L_star * (1.0 + 1e-12) + 1e-12) return;
    }
    const Vec3 tip = point_position(m, q, m.tip_body, m.tip_offset);
    const double d = (tip - target).norm();
    q_exact = q;
    distance_exact = d;
    if (k == 0 || d < result.L_star) {
      result.L_star = d;
      result.t_star = static_cast<double>(k) * h;
      result.tip_at_min = tip;
      k_min = k;
    }
  };
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(m.nv);
  auto record = [&](long k) {
    if (!sample || k % sample_every != 0) return;
    const double t = static_cast<double>(k) * h;
    controller(t, integrator->q(), integrator->qd(), tau);
    sample(TaskSample{t, integrator->q(), integrator->qd(), controller.phi(), tau});
  };
  consider(0);
  remember(0);
  record(0);
  for (long k = 1; k <= steps; ++k) {
    const StepStatus st = integrator->advance_to(static_cast<double>(k) * h);
    if (!st.ok()) {
      result.ok = false;
      result.message = st.message;
      result.L_star = failed_evaluation_penalty;
      result.steps = k;
      return result;
    }
    consider(k);
    remember(k);
    record(k);
  }
  result.steps = steps;
  continuous_minimum(result, around, k_min, captured_after);
  return result;
}

}  // namespace whip
