#include "dynamics/configuration.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/joint_configuration.hpp"
#include "dynamics/checks.hpp"

namespace whip {

Eigen::VectorXd neutral_configuration(const Model& model) {
  Eigen::VectorXd q(model.nq);
  joints::visit_joint_rules(model, [&](auto rules, const Joint& j, int) { rules.neutral(q.data() + j.iq); });
  return q;
}

void integrate_configuration(const Model& model, Eigen::Ref<Eigen::VectorXd> q, const VectorRef& qd, double h) {
  detail::check_size("integrate_configuration", "q", q.size(), "model.nq", model.nq);
  detail::check_size("integrate_configuration", "qd", qd.size(), "model.nv", model.nv);
  joints::visit_joint_rules(
      model, [&](auto rules, const Joint& j, int i) { rules.integrate(q.data() + j.iq, qd.data() + i, h); });
}

void difference_configuration(const Model& model, const VectorRef& q0, const VectorRef& q1,
                              Eigen::Ref<Eigen::VectorXd> v) {
  detail::check_size("difference_configuration", "q0", q0.size(), "model.nq", model.nq);
  detail::check_size("difference_configuration", "q1", q1.size(), "model.nq", model.nq);
  detail::check_size("difference_configuration", "v", v.size(), "model.nv", model.nv);
  joints::visit_joint_rules(model, [&](auto rules, const Joint& j, int i) {
    rules.difference(q0.data() + j.iq, q1.data() + j.iq, v.data() + i);
  });
}

void configuration_rate(const Model& model, const VectorRef& q, const VectorRef& qd, Eigen::Ref<Eigen::VectorXd> rate) {
  detail::check_size("configuration_rate", "q", q.size(), "model.nq", model.nq);
  detail::check_size("configuration_rate", "qd", qd.size(), "model.nv", model.nv);
  detail::check_size("configuration_rate", "rate", rate.size(), "model.nq", model.nq);
  joints::visit_joint_rules(model, [&](auto rules, const Joint& j, int i) {
    rules.rate(q.data() + j.iq, qd.data() + i, rate.data() + j.iq);
  });
}

void normalize_configuration(const Model& model, Eigen::Ref<Eigen::VectorXd> q) {
  joints::visit_joint_rules(model, [&](auto rules, const Joint& j, int) { rules.normalize(q.data() + j.iq); });
}

std::vector<std::string> configuration_names(const Model& model) {
  std::vector<std::string> names;
  joints::visit_joint_rules(model, [&](auto rules, const Joint& j, int) {
    for (int p = 0; p < rules.nq; ++p) names.push_back(rules.q_name(p, j.iq + p, j.slot + 1));
  });
  return names;
}

std::vector<std::string> velocity_names(const Model& model) {
  std::vector<std::string> names;
  joints::visit_joint_rules(model, [&](auto rules, const Joint& j, int i) {
    for (int p = 0; p < rules.nv; ++p) names.push_back(rules.v_name(p, i + p, j.slot + 1));
  });
  return names;
}

void check_configuration(const Model& model, const VectorRef& q, const char* what) {
  if (q.size() != model.nq)
    throw InputError(fmt::format("{} has {} numbers: expected nq = {}", what, q.size(), model.nq));
  joints::visit_joint_rules(model, [&](auto rules, const Joint& j, int i) {
    if (rules.vector) return;
    const double error = rules.norm_error(q.data() + j.iq);
    if (!(error <= 1e-9))
      throw InputError(fmt::format("{}: the rotation of '{}' (entries {} to {}) has norm {:.12g}: expected a unit "
                                   "quaternion (w, x, y, z)",
                                   what, model.joint_names[i], j.iq + 1, j.iq + rules.nq,
                                   q.segment(j.iq, rules.nq).norm()));
  });
}

double direction_norm_error(const Model& model, const VectorRef& q) {
  double e = 0.0;
  joints::visit_joint_rules(model, [&](auto rules, const Joint& j, int) {
    e = std::max(e, rules.norm_error(q.data() + j.iq));
  });
  return e;
}

bool vector_configuration(const Model& model) {
  bool vector = true;
  joints::visit_joint_rules(model, [&](auto rules, const Joint&, int) { vector = vector && rules.vector; });
  return vector;
}

std::string joint_kinds_text(const Model& model) {
  std::vector<std::pair<std::string, int>> counts;
  joints::visit_joint_rules(model, [&](auto rules, const Joint&, int) {
    auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& c) { return c.first == rules.name; });
    if (it == counts.end())
      counts.emplace_back(rules.name, 1);
    else
      ++it->second;
  });
  std::string text;
  for (const auto& [name, n] : counts) text += fmt::format("{}{} {}(s)", text.empty() ? "" : ", ", n, name);
  return text;
}

}  // namespace whip
