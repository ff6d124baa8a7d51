#include "optimize/task_accuracy.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "core/data.hpp"
#include "core/error.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/crba.hpp"

namespace whip {

TaskAccuracy parse_task_accuracy(const std::string& name) {
  if (name == "thesis") return TaskAccuracy::thesis;
  if (name == "converged") return TaskAccuracy::converged;
  throw InputError(fmt::format("accuracy '{}' is unknown: expected thesis or converged", name));
}

const char* to_string(TaskAccuracy accuracy) { return accuracy == TaskAccuracy::thesis ? "thesis" : "converged"; }

double damping_rate_max(const Model& model, const Eigen::VectorXd& q) {
  Data data(model);
  const Eigen::MatrixXd M = crba(model, data, q);
  const Eigen::MatrixXd B = model.damping.asDiagonal();
  // M^-1 B v = lambda v  <=>  B v = lambda M v: symmetric-definite, real lambda >= 0.
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(B, M, Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success) throw NumericalError("the damping modes' eigenvalues did not converge", 0.0);
  return solver.eigenvalues().maxCoeff();
}

double converged_step(const Model& model) {
  const double lambda = damping_rate_max(model, neutral_configuration(model));
  const double stable = lambda > 0.0 ? converged_stability_margin * rk4_real_stability / lambda : 1.0;
  for (double h : {5e-4, 2.5e-4, 2e-4, 1e-4, 5e-5, 2.5e-5, 1e-5})
    if (h <= converged_accuracy_step && h <= stable) return h;
  throw InputError(fmt::format("the model's fastest damped mode ({:.4g} 1/s) needs an RK4 step below 1e-5 s: "
                               "expected dampers that --accuracy converged can step (b / (m l^2) up to about 1e4 1/s)",
                               lambda));
}

IntegratorOptions converged_integrator(const Model& model, IntegratorOptions base) {
  base.kind = IntegratorKind::rk4;
  base.dt = converged_step(model);
  base.explicit_damping = false;
  return base;
}

}  // namespace whip
