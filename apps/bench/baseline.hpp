// The permanent baseline: the general 6-D ABA, RNEA and CRBA as they were
// before the joint-traits passes (6x6 inertias, Plücker transforms, every hinge
// treated alike). whip_bench times the passes against it in the same run and
// the tests check the passes against it (tests/test_passes_vs_baseline.cpp).
// Not part of the library: it has its own scratch and is linked only by the
// bench and the tests.
#pragma once
#include <vector>

#include <Eigen/Core>

#include "core/model.hpp"
#include "dynamics/aba.hpp"

namespace whip::baseline {

struct Scratch {
  explicit Scratch(const Model& model);
  std::vector<Transform> X;
  std::vector<Motion> v, a, c;
  std::vector<Force> f, pA;
  std::vector<Mat6> IA;
  std::vector<Vec6> U;
  Eigen::VectorXd D, u, qdd, tau;
  Eigen::MatrixXd M;
  int singular_joint = -1;
};

Status aba(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd, const VectorRef& tau,
           const AbaOptions& options = {});
const Eigen::VectorXd& rnea(const Model& model, Scratch& s, const VectorRef& q, const VectorRef& qd,
                            const VectorRef& qdd, const Vec3& base_acceleration = Vec3::Zero());
const Eigen::MatrixXd& crba(const Model& model, Scratch& s, const VectorRef& q);

}  // namespace whip::baseline
