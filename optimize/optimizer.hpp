// Derivative-free global optimisation through NLopt's C++ build (nlopt_cxx).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace whip {

// direct-l (GN_DIRECT_L), direct (GN_DIRECT), direct-l-rand, esch (GN_ESCH),
// ags (GN_AGS), isres (GN_ISRES), crs2 (GN_CRS2_LM), nelder-mead (LN_NELDERMEAD),
// sbplx (LN_SBPLX), bobyqa (LN_BOBYQA).
std::vector<std::string> optimizer_algorithms();
bool algorithm_is_stochastic(const std::string& name);

struct OptimizerOptions {
  std::string algorithm = "direct-l";
  int max_evaluations = 600;
  unsigned seed = 0;  // for the stochastic algorithms
  void validate() const;  // throws InputError
};

struct EvaluationRecord {
  int index = 0;  // 1-based
  Eigen::VectorXd params;
  double value = 0.0;
  double wall_s = 0.0;
  bool ok = true;
};

struct OptimizerResult {
  double best_value = 0.0;
  Eigen::VectorXd best_params;
  int evaluations = 0;
  double wall_s = 0.0;
  std::string algorithm;
  std::string stop_reason;
};

// The objective returns (value, ok); `on_evaluation` sees every evaluation as it completes.
using Objective = std::function<double(const Eigen::VectorXd& x, bool& ok)>;
using EvaluationCallback = std::function<void(const EvaluationRecord&)>;

// Minimises within [lower, upper] from x0 (the midpoint when empty).
OptimizerResult minimize(const Objective& objective, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                         Eigen::VectorXd x0, const OptimizerOptions& options, const EvaluationCallback& on_evaluation = {});

}  // namespace whip
