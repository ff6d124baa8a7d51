// Shared fixture for the integrator tests, in the manner of Drake's integrator
// test fixtures: the same checks run on every scheme (GENERATE over schemes()).
#pragma once
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/builders.hpp"
#include "integrators/simulation.hpp"
#include "tests/fitted_model.hpp"

namespace whip::test {

struct Scheme {
  std::string label;
  IntegratorOptions options;
};

inline IntegratorOptions scheme_options(IntegratorKind kind, double h, double rtol = 1e-10, bool adams = false) {
  IntegratorOptions o;
  o.kind = kind;
  o.dt = h;
  o.rtol = rtol;
  o.atol = 1e-2 * rtol;
  o.adams = adams;
  return o;
}

// Every scheme, fixed steps at h, CVODE (BDF and Adams) at rtol.
inline std::vector<Scheme> schemes(double h = 1e-3, double rtol = 1e-10) {
  return {{"semi-implicit-euler", scheme_options(IntegratorKind::semi_implicit_euler, h)},
          {"symplectic", scheme_options(IntegratorKind::symplectic, h)},
          {"rk4", scheme_options(IntegratorKind::rk4, h)},
          {"cvode-bdf", scheme_options(IntegratorKind::cvode, h, rtol)},
          {"cvode-adams", scheme_options(IntegratorKind::cvode, h, rtol, true)}};
}

inline Model planar_chain(int nodes, double length, double mass, double stiffness, double damping) {
  return build_model(WhipSpec::uniform(nodes, length, mass, stiffness, damping), ArmKind::none);
}

inline Model fitted_whip() { return build_model(fitted_spec(25), ArmKind::none); }

// The state (q, qd) reached at T from (q0, qd0) at t = 0.
inline Eigen::VectorXd final_state(const Model& model, const Inputs& inputs, const IntegratorOptions& options,
                                   const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0, double T) {
  auto integrator = make_integrator(model, inputs, options);
  integrator->reset(0.0, q0, qd0);
  const StepStatus s = integrator->advance_to(T);
  if (!s.ok()) throw std::runtime_error(s.message);
  Eigen::VectorXd x(2 * model.nv);
  x << integrator->q(), integrator->qd();
  return x;
}

// Least-squares slope of log(y) against log(x).
inline double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0.0, my = 0.0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += std::log(x[i]) / n;
    my += std::log(y[i]) / n;
  }
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
    sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
  }
  return sxy / sxx;
}

// max |E - E(row0)| / |E(row0)| over rows [from, to).
inline double max_energy_deviation(const Trajectory& tr, int row0, int from, int to) {
  const double e0 = tr.total_energy(row0);
  double out = 0.0;
  for (int r = from; r < to; ++r) out = std::max(out, std::abs(tr.total_energy(r) - e0) / std::abs(e0));
  return out;
}

}  // namespace whip::test
