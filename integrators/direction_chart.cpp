#include "integrators/direction_chart.hpp"

#include <cmath>

namespace whip {

DirectionChart::DirectionChart(const Model& model, double max_angle)
    : tan2_max_(std::tan(max_angle) * std::tan(max_angle)) {
  for (int i = 0; i < model.nv; ++i) {
    const Joint& j = model.joint[i];
    if (j.kind == joint_kind::direction_first) {
      Node n;
      n.body = i;
      n.iq = j.iq;
      nodes_.push_back(n);
    } else if (j.kind != joint_kind::direction_second) {
      hinge_body_.push_back(i);
      hinge_iq_.push_back(j.iq);
    }
  }
}

void DirectionChart::set_centre(Node& node, const Vec3& d) {
  node.r = d.normalized();
  // t1: r x e_k for the axis e_k least aligned with r, then t2 = r x t1.
  Eigen::Index k = 0;
  node.r.cwiseAbs().minCoeff(&k);
  node.t1 = node.r.cross(Vec3::Unit(k)).normalized();
  node.t2 = node.r.cross(node.t1);
}

void DirectionChart::centre(const double* q, double* y) {
  for (std::size_t h = 0; h < hinge_body_.size(); ++h) y[hinge_body_[h]] = q[hinge_iq_[h]];
  for (Node& n : nodes_) {
    set_centre(n, Vec3(q[n.iq], q[n.iq + 1], q[n.iq + 2]));
    y[n.body] = y[n.body + 1] = 0.0;
  }
}

int DirectionChart::recentre(double* y) {
  int count = 0;
  for (Node& n : nodes_) {
    const double p1 = y[n.body], p2 = y[n.body + 1];
    if (p1 * p1 + p2 * p2 < (1.0 - 1e-9) * tan2_max_) continue;
    set_centre(n, n.r + p1 * n.t1 + p2 * n.t2);
    y[n.body] = y[n.body + 1] = 0.0;
    ++count;
  }
  return count;
}

void DirectionChart::configuration(const double* y, double* q) const {
  for (std::size_t h = 0; h < hinge_body_.size(); ++h) q[hinge_iq_[h]] = y[hinge_body_[h]];
  for (const Node& n : nodes_) {
    const Vec3 d = (n.r + y[n.body] * n.t1 + y[n.body + 1] * n.t2).normalized();
    for (int k = 0; k < 3; ++k) q[n.iq + k] = d[k];
  }
}

void DirectionChart::chart_rate(const double* y, const double* q, const double* qd, double* ydot) {
  for (int b : hinge_body_) ydot[b] = qd[b];
  for (const Node& n : nodes_) {
    direction_calc(q + n.iq, scratch_);
    const Vec3 dd = direction_rate(scratch_, qd[n.body], qd[n.body + 1]);
    const double rd = n.r.dot(scratch_.d), rdd = n.r.dot(dd);
    ydot[n.body] = (n.t1.dot(dd) - y[n.body] * rdd) / rd;
    ydot[n.body + 1] = (n.t2.dot(dd) - y[n.body + 1] * rdd) / rd;
  }
}

void DirectionChart::root_functions(const double* y, double* g) const {
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const Node& n = nodes_[k];
    g[k] = tan2_max_ - (y[n.body] * y[n.body] + y[n.body + 1] * y[n.body + 1]);
  }
}

}  // namespace whip
