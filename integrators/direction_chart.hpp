// CVODE's coordinates for a model with direction nodes: a local chart of the
// configuration, so CVODE integrates a plain vector ODE. A hinge's chart
// coordinate is its angle (one number). A direction node's configuration is a
// rotation (core/direction_node.hpp), so its chart has three numbers: the
// Gibbs vector p of its turn from a centre rotation C,
//   Q = C (x) (1, p) / |(1, p)|,  |p| = tan(alpha / 2) for a turn by alpha,
//   p' = 1/2 (w + p x w + p (p . w)),  w = (u1, -u2, 0) the body rate,
// regular for every turn short of a half turn. The chart is re-centred (C <- Q,
// p <- 0, then CVodeReInit) only when a node's turn from its centre passes
// `max_angle`: CVODE finds that instant as a root of tan^2(max_angle / 2) - |p|^2,
// so between re-centrings the multistep history survives. The chart has
// nv + (direction nodes) coordinates: the turn about the link is a coordinate
// too, although it has no rate of its own (it follows from the path). A ball
// joint (core/ball_joint.hpp) is charted the same way, with w = (u1, u2, u3)
// and 3 coordinates for its 3 rates.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/direction_node.hpp"
#include "core/model.hpp"

namespace whip {

class DirectionChart {
 public:
  explicit DirectionChart(const Model& model, double max_angle = 2.0);
  int size() const { return size_; }  // chart coordinates: the hinges' and 3 per direction node
  int roots() const { return static_cast<int>(nodes_.size()); }  // one root function per direction node

  // Centres every node's chart on q's rotations; writes the chart coordinates of q into y (size()).
  void centre(const double* q, double* y);
  // Re-centres the nodes at or past max_angle (y: the coordinates, rewritten); returns how many.
  int recentre(double* y);
  // q (size nq) from the chart coordinates y.
  void configuration(const double* y, double* q) const;
  // y' (size()) at chart coordinates y with rates qd (size nv).
  void chart_rate(const double* y, const double* qd, double* ydot) const;
  // tan^2(max_angle / 2) - |p|^2 per node (CVODE's root functions).
  void root_functions(const double* y, double* g) const;

 private:
  struct Node {
    int body = 0, iq = 0, iy = 0;  // first body (its rates at body, body + 1), Q at iq, p at iy
    Vec3 (*body_rate)(const double* qd) = nullptr;  // its rates -> the body angular velocity (the joint's rules)
    Vec4 centre = Vec4(1.0, 0.0, 0.0, 0.0);
  };
  Vec4 rotation(const Node& n, const double* y) const;
  std::vector<Node> nodes_;
  std::vector<int> hinge_body_, hinge_iq_, hinge_iy_;
  int size_ = 0;
  double tan2_max_;
};

}  // namespace whip
