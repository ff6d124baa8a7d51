// The robustness analysis (thesis §7.5): table 7.4's statistics against hand
// computation, the grid's point counts, and a grid whose values do not depend
// on the thread count.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/presets.hpp"
#include "apps/studies/evaluation_log.hpp"
#include "apps/studies/landscape_study.hpp"
#include "optimize/landscape.hpp"
#include "core/io/parallel.hpp"
#include "optimize/thesis_data.hpp"

using namespace whip;

namespace {

// Five rows pass L < 0.05 (one of them on the boundary does not, one failed
// one does not); parameters chosen so the statistics are easy by hand.
const char* synthetic_csv =
    "index,phi_1i,phi_2i,phi_1f,phi_2f,D,L,wall_s,ok\n"
    "1,-1.0,1.0,1.5,0.0,0.6,0.040,0.01,1\n"
    "2,-1.2,1.4,1.5,0.1,0.7,0.030,0.01,1\n"
    "3,-1.4,1.8,1.5,0.2,0.8,0.020,0.01,1\n"
    "4,-0.2,0.2,0.1,3.0,1.2,0.050,0.01,1\n"   // L = threshold: left out
    "5,-0.3,0.3,0.2,2.0,1.1,0.300,0.01,1\n"   // far: left out
    "6,-0.4,0.4,0.3,1.0,1.0,0.010,0.01,0\n";  // failed: left out

}  // namespace

TEST_CASE("table 7.4's statistics match a hand computation", "[landscape]") {
  std::istringstream in(synthetic_csv);
  const EvaluationLog log = studies::parse_evaluations_csv(in, "synthetic");
  REQUIRE(log.size() == 6);
  REQUIRE(log.names == std::vector<std::string>{"phi_1i", "phi_2i", "phi_1f", "phi_2f", "D"});
  const SampleStatistics s = sample_statistics(log, 0.05);
  REQUIRE(s.samples == 3);
  // phi_1i: -1.0, -1.2, -1.4: mean -1.2, sample std 0.2 (squares 0.04 + 0 + 0.04 over N - 1 = 2).
  const ParameterStatistics& a = s.parameters[0];
  CHECK(a.mean == Approx(-1.2).epsilon(1e-14));
  CHECK(a.std == Approx(0.2).epsilon(1e-12));
  CHECK(a.max == -1.0);
  CHECK(a.min == -1.4);
  CHECK(a.cov == Approx(0.2 / 1.2).epsilon(1e-12));
  CHECK(a.se == Approx(0.2 / std::sqrt(3.0)).epsilon(1e-12));
  // phi_2i: 1.0, 1.4, 1.8: mean 1.4, std 0.4.
  CHECK(s.parameters[1].mean == Approx(1.4).epsilon(1e-14));
  CHECK(s.parameters[1].std == Approx(0.4).epsilon(1e-12));
  // phi_1f constant: std 0, C.O.V. 0.
  CHECK(s.parameters[2].std == 0.0);
  CHECK(s.parameters[2].cov == 0.0);
  // phi_2f: 0, 0.1, 0.2: std 0.1, mean 0.1, C.O.V. 1.
  CHECK(s.parameters[3].cov == Approx(1.0).epsilon(1e-12));
  CHECK(s.parameters[4].std == Approx(0.1).epsilon(1e-12));

  // The two most dispersed are phi_2i (0.4) and phi_1i (0.2): the grid, in index order.
  const LandscapeGrid g = make_landscape_grid(s, 0.1);
  CHECK(g.axis_a == 0);
  CHECK(g.axis_b == 1);
  CHECK(g.a.size() == 5);  // -1.4 .. -1.0
  CHECK(g.b.size() == 9);  // 1.0 .. 1.8
  CHECK(g.base[2] == Approx(1.5));
  CHECK(g.base[4] == Approx(0.7));
  const Eigen::VectorXd p = g.point(9 + 3);  // row 1, column 3
  CHECK(p[0] == Approx(-1.3));
  CHECK(p[1] == Approx(1.3));
  CHECK(p[3] == Approx(0.1));
}

TEST_CASE("too few samples and malformed logs are refused", "[landscape]") {
  std::istringstream in(synthetic_csv);
  const EvaluationLog log = studies::parse_evaluations_csv(in, "synthetic");
  REQUIRE_THROWS_AS(sample_statistics(log, 0.025), InputError);  // one sample
  std::istringstream bad_header("index,a,b,wall_s\n1,2,3,4\n");
  REQUIRE_THROWS_AS(studies::parse_evaluations_csv(bad_header, "x"), InputError);
  std::istringstream bad_cell("index,a,b,L\n1,2,zz,4\n");
  REQUIRE_THROWS_AS(studies::parse_evaluations_csv(bad_cell, "x"), InputError);
  std::istringstream short_row("index,a,b,L\n1,2,4\n");
  REQUIRE_THROWS_AS(studies::parse_evaluations_csv(short_row, "x"), InputError);
}

TEST_CASE("grid axes: min + 0.01 k for k = 0 .. floor((max - min) / 0.01)", "[landscape]") {
  CHECK(grid_axis(0.0, 0.05, 0.01).size() == 6);  // a whole number of steps keeps its end point
  CHECK(grid_axis(0.0, 0.049, 0.01).size() == 5);
  CHECK(grid_axis(1.0, 1.0, 0.01).size() == 1);
  const auto v = grid_axis(-1.5417, -1.1345, 0.01);
  CHECK(v.front() == -1.5417);
  CHECK(v[7] == -1.5417 + 0.07);
  REQUIRE_THROWS_AS(grid_axis(1.0, 0.0, 0.01), InputError);
  REQUIRE_THROWS_AS(grid_axis(0.0, 1.0, 0.0), InputError);
}

TEST_CASE("table 7.4 is embedded and gives the thesis's 41 x 82 = 3362 points", "[landscape]") {
  const SampleStatistics s = thesis_table_7_4();
  REQUIRE(s.names == std::vector<std::string>{"phi_1i", "phi_2i", "phi_1f", "phi_2f", "D"});
  REQUIRE(s.samples == 339);
  CHECK(s.parameters[0].mean == -1.3185);
  CHECK(s.parameters[1].std == 0.0804);
  const LandscapeGrid g = make_landscape_grid(s);
  CHECK(g.axis_a == 0);  // phi_1i
  CHECK(g.axis_b == 1);  // phi_2i
  CHECK(g.a.size() == 41);
  CHECK(g.b.size() == 82);
  CHECK(g.size() == 3362);
  CHECK(g.base[2] == 1.5672);
  CHECK(g.base[3] == 0.0267);
  CHECK(g.base[4] == 0.6751);
  // Table C.1 is embedded too.
  const auto c1 = nlohmann::json::parse(thesis_data("table_c_1"));
  CHECK(c1.at("whips").at("short").at(1).get<double>() == 0.0323);
  REQUIRE_THROWS_AS(thesis_data("table_9_9"), InputError);
}

TEST_CASE("the statistics file format round-trips and checks its lengths", "[landscape]") {
  const std::string text =
      R"({"parameters": ["a", "b"], "mean": [0, 1], "std": [0.1, 0.2], "max": [0.5, 2], "min": [-0.5, 0]})";
  const SampleStatistics s = parse_statistics_json(text, "t");
  CHECK(s.parameters[1].max == 2.0);
  CHECK(std::isnan(s.parameters[0].cov));
  const SampleStatistics nested = parse_statistics_json(R"({"statistics": )" + text + "}", "t");
  CHECK(nested.names == s.names);
  REQUIRE_THROWS_AS(parse_statistics_json(R"({"parameters": ["a", "b"], "mean": [0], "std": [0, 0], "max": [1, 1], "min": [0, 0]})", "t"),
                    InputError);
  REQUIRE_THROWS_AS(parse_statistics_json("{", "t"), InputError);
}

TEST_CASE("parallel_for runs every job once and rethrows a job's exception", "[landscape]") {
  std::vector<int> hits(1000, 0);
  parallel_for(1000, 3, [&](int i) { hits[static_cast<std::size_t>(i)] += 1; });
  for (int h : hits) REQUIRE(h == 1);
  REQUIRE_THROWS_AS(parallel_for(50, 2,
                                 [](int i) {
                                   if (i == 17) throw InputError("job 17");
                                 }),
                    InputError);
}

TEST_CASE("the landscape grid is bit-identical on 1 and 2 threads", "[landscape]") {
  const Model model = build_model(preset("short").whip, ArmKind::planar);
  TaskOptions o;
  o.gains = ImpedanceGains::planar();
  o.target = default_target(model, TaskKind::planar);
  o.duration = 0.25;  // the movement starts at t0 = 0.1: short, but not trivial
  WhipTask task(model, TaskKind::planar, o);
  LandscapeGrid g;
  g.axis_a = 0;
  g.axis_b = 1;
  g.a = grid_axis(-1.40, -1.30, 0.05);  // 3
  g.b = grid_axis(1.60, 1.70, 0.05);    // 3
  g.base.resize(5);
  g.base << -1.3185, 1.6798, 1.5672, 0.0267, 0.6751;
  std::size_t calls = 0;
  const LandscapeResult one = studies::evaluate_landscape(task, g, 1, [&](std::size_t done) { calls = done; });
  const LandscapeResult two = studies::evaluate_landscape(task, g, 2);
  REQUIRE(calls == 9);
  REQUIRE(one.failed == 0);
  REQUIRE(one.L == two.L);  // exact equality: bit-identical
  REQUIRE(one.t_star == two.t_star);
  REQUIRE(one.argmin == two.argmin);
  // The values are the plain single evaluations.
  REQUIRE(one.L[4] == task.evaluate(g.point(4)).L_star);
  // Not all equal: the grid varies the initial posture.
  REQUIRE(one.L.front() != one.L.back());
}
