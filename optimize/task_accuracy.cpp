#include "optimize/task_accuracy.hpp"

#include <algorithm>
#include <cmath>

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

namespace {

// The largest eigenvalue of M(q)^-1 D for a diagonal D >= 0: D v = lambda M v is
// symmetric-definite, so lambda is real and >= 0.
double rate_max(const Model& model, const Eigen::VectorXd& q, const Eigen::VectorXd& diagonal) {
  Data data(model);
  const Eigen::MatrixXd M = crba(model, data, q);
  const Eigen::MatrixXd D = diagonal.asDiagonal();
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(D, M, Eigen::EigenvaluesOnly);
  if (solver.info() != Eigen::Success) throw NumericalError("the model's modes did not converge", 0.0);
  return std::max(0.0, solver.eigenvalues().maxCoeff());
}

}  // namespace

double damping_rate_max(const Model& model, const Eigen::VectorXd& q) { return rate_max(model, q, model.damping); }

double spring_frequency_max(const Model& model, const Eigen::VectorXd& q) {
  return std::sqrt(rate_max(model, q, model.stiffness));
}

IntegratorOptions converged_integrator(const Model& model, IntegratorOptions base) {
  const Eigen::VectorXd q = neutral_configuration(model);
  const double lambda = damping_rate_max(model, q), omega = spring_frequency_max(model, q);
  const double c = converged_stability_margin;
  base.explicit_damping = false;
  for (double h : {5e-4, 2.5e-4, 2e-4, 1e-4, 5e-5, 2.5e-5, 1e-5}) {
    if (h > converged_accuracy_step || h * omega > c * rk3_imaginary_stability) continue;
    const bool rk4_stable = h * lambda <= c * rk4_real_stability && h * omega <= c * rk4_imaginary_stability;
    base.kind = rk4_stable ? IntegratorKind::rk4 : IntegratorKind::imex;  // the dampers implicit when stiff
    base.dt = h;
    return base;
  }
  throw InputError(fmt::format("the model's fastest spring mode ({:.4g} rad/s) needs a step below 1e-5 s: "
                               "expected springs that the converged task can step",
                               omega));
}

}  // namespace whip
