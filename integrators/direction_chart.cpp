#include "integrators/direction_chart.hpp"

#include <cmath>

#include "core/joint_configuration.hpp"

namespace whip {

DirectionChart::DirectionChart(const Model& model, double max_angle)
    : tan2_max_(std::tan(0.5 * max_angle) * std::tan(0.5 * max_angle)) {
  joints::visit_joint_rules(model, [&](auto rules, const Joint& j, int i) {
    using Rules = decltype(rules);
    if constexpr (Rules::vector) {  // an angle: its own chart coordinate
      hinge_body_.push_back(i);
      hinge_iq_.push_back(j.iq);
      hinge_iy_.push_back(size_++);
    } else {  // a rotation: 3 Gibbs coordinates
      Node n;
      n.body_rate = &Rules::body_rate;
      n.body = i;
      n.iq = j.iq;
      n.iy = size_;
      nodes_.push_back(n);
      size_ += 3;
    }
  });
}

Vec4 DirectionChart::rotation(const Node& n, const double* y) const {
  const double* p = y + n.iy;
  const Vec4 local = Vec4(1.0, p[0], p[1], p[2]).normalized();
  return quaternion_product(n.centre, local).normalized();
}

void DirectionChart::centre(const double* q, double* y) {
  for (std::size_t h = 0; h < hinge_body_.size(); ++h) y[hinge_iy_[h]] = q[hinge_iq_[h]];
  for (Node& n : nodes_) {
    n.centre = Vec4(q[n.iq], q[n.iq + 1], q[n.iq + 2], q[n.iq + 3]).normalized();
    y[n.iy] = y[n.iy + 1] = y[n.iy + 2] = 0.0;
  }
}

int DirectionChart::recentre(double* y) {
  int count = 0;
  for (Node& n : nodes_) {
    const double* p = y + n.iy;
    if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] < (1.0 - 1e-9) * tan2_max_) continue;
    n.centre = rotation(n, y);
    y[n.iy] = y[n.iy + 1] = y[n.iy + 2] = 0.0;
    ++count;
  }
  return count;
}

void DirectionChart::configuration(const double* y, double* q) const {
  for (std::size_t h = 0; h < hinge_body_.size(); ++h) q[hinge_iq_[h]] = y[hinge_iy_[h]];
  for (const Node& n : nodes_) {
    const Vec4 Q = rotation(n, y);
    for (int k = 0; k < 4; ++k) q[n.iq + k] = Q[k];
  }
}

void DirectionChart::chart_rate(const double* y, const double* qd, double* ydot) const {
  for (std::size_t h = 0; h < hinge_body_.size(); ++h) ydot[hinge_iy_[h]] = qd[hinge_body_[h]];
  for (const Node& n : nodes_) {
    const Eigen::Map<const Vec3> p(y + n.iy);
    const Vec3 w = n.body_rate(qd + n.body);
    Eigen::Map<Vec3>(ydot + n.iy) = 0.5 * (w + p.cross(w) + p * p.dot(w));
  }
}

void DirectionChart::root_functions(const double* y, double* g) const {
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const double* p = y + nodes_[k].iy;
    g[k] = tan2_max_ - (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  }
}

}  // namespace whip
