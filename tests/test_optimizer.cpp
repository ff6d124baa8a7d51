// The NLopt wrapper on functions with known minima.
#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "optimize/optimizer.hpp"

using namespace whip;

TEST_CASE("DIRECT-L finds a shifted quadratic's minimum and logs every evaluation", "[optimize]") {
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(3, -1.0), hi = Eigen::VectorXd::Constant(3, 2.0);
  Eigen::VectorXd centre(3);
  centre << 0.3, -0.4, 1.2;
  int seen = 0;
  OptimizerOptions o;
  o.max_evaluations = 400;
  const auto r = minimize([&](const Eigen::VectorXd& x, bool&) { return (x - centre).squaredNorm(); }, lo, hi, {}, o,
                          [&](const EvaluationRecord& e) { REQUIRE(e.index == ++seen); });
  REQUIRE(r.evaluations == seen);
  REQUIRE(r.evaluations <= 400);
  REQUIRE((r.best_params - centre).norm() < 2e-2);  // DIRECT's cell size after ~400 samples
  REQUIRE(r.best_value == Approx((r.best_params - centre).squaredNorm()));
}

TEST_CASE("AGS is available (NLopt's C++ build is linked)", "[optimize]") {
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(2, -1.0), hi = Eigen::VectorXd::Constant(2, 1.0);
  OptimizerOptions o;
  o.algorithm = "ags";
  o.max_evaluations = 200;
  const auto r = minimize([](const Eigen::VectorXd& x, bool&) { return (x.array() - 0.25).square().sum(); }, lo, hi, {}, o);
  REQUIRE(r.evaluations > 0);
  REQUIRE(r.best_value < 1e-2);
}

TEST_CASE("stochastic runs repeat with the same seed", "[optimize]") {
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(2, -1.0), hi = Eigen::VectorXd::Constant(2, 1.0);
  OptimizerOptions o;
  o.algorithm = "esch";
  o.max_evaluations = 150;
  o.seed = 42;
  auto f = [](const Eigen::VectorXd& x, bool&) { return x.squaredNorm(); };
  const auto a = minimize(f, lo, hi, {}, o), b = minimize(f, lo, hi, {}, o);
  REQUIRE(a.best_value == b.best_value);
  REQUIRE(a.best_params == b.best_params);
}

TEST_CASE("an unknown algorithm is refused", "[optimize]") {
  OptimizerOptions o;
  o.algorithm = "simplex-magic";
  REQUIRE_THROWS_AS(o.validate(), InputError);
}
