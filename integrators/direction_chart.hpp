// CVODE's coordinates for a model with direction nodes: a local chart of the
// configuration with one number per DOF (nv in all), so CVODE integrates a
// plain vector ODE. A hinge's chart coordinate is its angle. A direction
// node's are the gnomonic coordinates about a centre direction r with an
// orthonormal tangent basis (t1, t2):
//   d = (r + phi1 t1 + phi2 t2) / |r + phi1 t1 + phi2 t2|,  phi_k = t_k . d / r . d,
//   phi_k' = (t_k . d' - phi_k r . d') / r . d,
// regular on the open hemisphere about r. The chart is re-centred (r <- d,
// phi <- 0, then CVodeReInit) only when a node's angle from its centre passes
// `max_angle`: CVODE finds that instant as a root of tan^2(max_angle) - |phi|^2,
// so between re-centrings the multistep history survives.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/direction_node.hpp"
#include "core/model.hpp"

namespace whip {

class DirectionChart {
 public:
  explicit DirectionChart(const Model& model, double max_angle = 1.0);
  int roots() const { return static_cast<int>(nodes_.size()); }  // one root function per direction node

  // Centres every node's chart on q's directions; writes the chart coordinates of q into y (size nv).
  void centre(const double* q, double* y);
  // Re-centres the nodes at or past max_angle (y: the coordinates, rewritten); returns how many.
  int recentre(double* y);
  // q (size nq) from the chart coordinates y.
  void configuration(const double* y, double* q) const;
  // y' (size nv) at chart coordinates y with rates qd; q the matching configuration.
  void chart_rate(const double* y, const double* q, const double* qd, double* ydot);
  // tan^2(max_angle) - |phi|^2 per node (CVODE's root functions).
  void root_functions(const double* y, double* g) const;

 private:
  struct Node {
    int body = 0, iq = 0;  // first body (its rates at body, body + 1), d at iq
    Vec3 r = Vec3(0.0, 0.0, -1.0), t1 = Vec3::UnitX(), t2 = Vec3::UnitY();
  };
  void set_centre(Node& node, const Vec3& d);
  std::vector<Node> nodes_;
  std::vector<int> hinge_body_, hinge_iq_;
  double tan2_max_;
  DirectionScratch scratch_;
};

}  // namespace whip
