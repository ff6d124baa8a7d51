// The optimiser comparison (appendix C): independent runs on the point runner give
// the same results as one after another, with NLopt's thread-local random state.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/error.hpp"
#include "apps/studies/optimizer_comparison.hpp"
#include "optimize/compare.hpp"

using namespace whip;

namespace {

std::vector<ComparisonJob> jobs() {
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(3, -1.0), hi = Eigen::VectorXd::Constant(3, 2.0);
  // A bumpy function, so the stochastic runs differ by seed.
  const Objective f = [](const Eigen::VectorXd& x, bool&) {
    return (x.array() - 0.3).square().sum() + 0.1 * std::sin(9.0 * x[0]) * std::cos(7.0 * x[1]);
  };
  std::vector<ComparisonJob> js;
  for (const char* a : {"esch", "direct-l", "isres"})
    for (unsigned s = 0; s < 3; ++s) js.push_back({"bumpy", a, s, f, lo, hi, 1.0 + s});
  return js;
}

}  // namespace

TEST_CASE("comparison runs are the same on 1 and 2 threads", "[compare]") {
  const auto js = jobs();
  int seen = 0;
  const auto one = studies::run_comparison(js, 120, 1, [&](int, const EvaluationRecord&) { ++seen; });
  const auto two = studies::run_comparison(js, 120, 2);
  REQUIRE(seen == static_cast<int>(js.size()) * 120);
  REQUIRE(one.size() == js.size());
  for (std::size_t i = 0; i < js.size(); ++i) {
    INFO(js[i].algorithm << " seed " << js[i].seed);
    REQUIRE(one[i].algorithm == js[i].algorithm);
    REQUIRE(one[i].seed == js[i].seed);
    REQUIRE(one[i].values.size() == 120);
    REQUIRE(one[i].values == two[i].values);
    REQUIRE(one[i].result.best_value == two[i].result.best_value);
  }
  // ESCH's seeds give different searches.
  REQUIRE(one[0].values != one[1].values);
  REQUIRE(one[0].stochastic);
  REQUIRE_FALSE(one[3].stochastic);
}

TEST_CASE("best-so-far and mean ± sd summaries", "[compare]") {
  REQUIRE(best_so_far({3.0, 1.0, 2.0, 0.5}) == std::vector<double>{3.0, 1.0, 1.0, 0.5});
  const ValueSummary s = summarize({1.0, 2.0, 3.0});
  CHECK(s.n == 3);
  CHECK(s.mean == Approx(2.0));
  CHECK(s.sd == Approx(1.0));  // sample sd: (1 + 0 + 1) / 2
  CHECK(s.min == 1.0);
  CHECK(s.max == 3.0);
  CHECK(summarize({0.7}).sd == 0.0);
  CHECK(summarize({}).n == 0);
}

TEST_CASE("a comparison with an unknown algorithm is refused", "[compare]") {
  auto js = jobs();
  js[0].algorithm = "simplex-magic";
  REQUIRE_THROWS_AS(studies::run_comparison(js, 10, 1), InputError);
}
