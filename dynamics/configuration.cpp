#include "dynamics/configuration.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/ball_joint.hpp"
#include "core/direction_node.hpp"
#include "core/error.hpp"
#include "dynamics/checks.hpp"

namespace whip {

Eigen::VectorXd neutral_configuration(const Model& model) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  for (int i = 0; i < model.nv; ++i)
    if (owns_quaternion(model, i)) q[model.joint[i].iq] = 1.0;  // Q = (1, 0, 0, 0)
  return q;
}

namespace {

// Each configuration block in joint order: a hinge's angle, a direction
// node's quaternion, or a ball joint's quaternion.
template <class Hinge, class Direction, class Ball>
void for_each_block(const Model& model, Hinge&& hinge, Direction&& direction, Ball&& ball) {
  for (int i = 0; i < model.nv; ++i) {
    const Joint& j = model.joint[i];
    if (j.kind == joint_kind::direction_first)
      direction(j, i);
    else if (j.kind == joint_kind::ball_first)
      ball(j, i);
    else if (j.nq == 1)
      hinge(j, i);
  }
}

Vec3 ball_rates(const VectorRef& qd, int i) { return Vec3(qd[i], qd[i + 1], qd[i + 2]); }

}  // namespace

void integrate_configuration(const Model& model, Eigen::Ref<Eigen::VectorXd> q, const VectorRef& qd, double h) {
  detail::check_size("integrate_configuration", "q", q.size(), "model.nq", model.nq);
  detail::check_size("integrate_configuration", "qd", qd.size(), "model.nv", model.nv);
  for_each_block(
      model, [&](const Joint& j, int i) { q[j.iq] += h * qd[i]; },
      [&](const Joint& j, int i) { q.segment<4>(j.iq) = direction_step(q.data() + j.iq, qd[i], qd[i + 1], h); },
      [&](const Joint& j, int i) { q.segment<4>(j.iq) = ball_step(q.data() + j.iq, ball_rates(qd, i), h); });
}

void configuration_rate(const Model& model, const VectorRef& q, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> rate) {
  detail::check_size("configuration_rate", "q", q.size(), "model.nq", model.nq);
  detail::check_size("configuration_rate", "qd", qd.size(), "model.nv", model.nv);
  detail::check_size("configuration_rate", "rate", rate.size(), "model.nq", model.nq);
  for_each_block(
      model, [&](const Joint& j, int i) { rate[j.iq] = qd[i]; },
      [&](const Joint& j, int i) { rate.segment<4>(j.iq) = direction_rate(q.data() + j.iq, qd[i], qd[i + 1]); },
      [&](const Joint& j, int i) { rate.segment<4>(j.iq) = ball_rate(q.data() + j.iq, ball_rates(qd, i)); });
}

void normalize_configuration(const Model& model, Eigen::Ref<Eigen::VectorXd> q) {
  for (int i = 0; i < model.nv; ++i)
    if (owns_quaternion(model, i)) q.segment<4>(model.joint[i].iq).normalize();
}

std::vector<std::string> configuration_names(const Model& model) {
  std::vector<std::string> names;
  int node = 0;
  for (int i = 0; i < model.nv; ++i) {
    const Joint& j = model.joint[i];
    if (j.kind == joint_kind::direction_first) {
      ++node;
      for (const char* part : {"w", "x", "y", "z"}) names.push_back("quat" + std::to_string(node) + "_" + part);
    } else if (j.kind == joint_kind::ball_first) {
      for (const char* part : {"w", "x", "y", "z"}) names.push_back("ball" + std::to_string(j.slot + 1) + "_" + part);
    } else if (j.nq == 1) {
      names.push_back("q" + std::to_string(j.iq + 1));
    }
  }
  return names;
}

void check_configuration(const Model& model, const VectorRef& q, const char* what) {
  if (q.size() != model.nq)
    throw InputError(fmt::format("{} has {} numbers: expected nq = {}", what, q.size(), model.nq));
  for (int i = 0; i < model.nv; ++i) {
    if (!owns_quaternion(model, i)) continue;
    const int iq = model.joint[i].iq;
    const double norm = q.segment<4>(iq).norm();
    if (!(std::abs(norm - 1.0) <= 1e-9))
      throw InputError(fmt::format("{}: the rotation of '{}' (entries {} to {}) has norm {:.12g}: expected a unit "
                                   "quaternion (w, x, y, z)",
                                   what, model.joint_names[i], iq + 1, iq + 4, norm));
  }
}

double direction_norm_error(const Model& model, const VectorRef& q) {
  double e = 0.0;
  for (int i = 0; i < model.nv; ++i)
    if (owns_quaternion(model, i)) e = std::max(e, std::abs(q.segment<4>(model.joint[i].iq).norm() - 1.0));
  return e;
}

}  // namespace whip
