// Numerical yardsticks shared by the tests: machine epsilon and the 2-norm
// condition number of a symmetric positive definite matrix (e.g. M(q)).
#pragma once
#include <limits>

#include <Eigen/Dense>

inline constexpr double kEps = std::numeric_limits<double>::epsilon();

inline double condition_number(const Eigen::MatrixXd& M) {
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(M, Eigen::EigenvaluesOnly);
  return es.eigenvalues().maxCoeff() / es.eigenvalues().minCoeff();
}
