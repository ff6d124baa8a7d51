// The sweep runner (issue 18): its points, its spec's errors, and a run on
// threads that resumes to the same table.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <string>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "apps/studies/sweep_study.hpp"
#include "control/impedance.hpp"
#include "core/error.hpp"
#include "optimize/sweep_sample.hpp"

using namespace whip;
namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The table without its last (timing) column.
std::string untimed(const fs::path& p) {
  std::istringstream in(read(p));
  std::string out, line;
  while (std::getline(in, line)) out += line.substr(0, line.rfind(',')) + "\n";
  return out;
}

const char* kSpec = R"({"task": {"task": "planar", "whip": "fitted", "duration": 0.4}, "base": "thesis",
  "parameters": [{"name": "phi_1f", "from": 1.5, "to": 1.6, "count": 3}, {"name": "D", "from": 0.7, "to": 0.9, "count": 4}]})";

// The message of the InputError that parsing this spec throws ("no error" when none).
std::string spec_error(const std::string& json) {
  try {
    studies::parse_sweep_spec(json, "spec");
  } catch (const InputError& e) {
    return std::string(e.what());
  }
  return std::string("no error");
}

}  // namespace

TEST_CASE("sweep points: the grid's order, the Latin hypercube's strata, seeded samples", "[sweep]") {
  const SweepPlan grid({{"a", 0.0, 1.0, 3}, {"b", 10.0, 20.0, 2}}, {});
  REQUIRE(grid.size() == 6);
  REQUIRE(grid.point(0) == Eigen::Vector2d(0.0, 10.0));
  REQUIRE(grid.point(1) == Eigen::Vector2d(0.0, 20.0));  // the last parameter varies fastest
  REQUIRE(grid.point(5) == Eigen::Vector2d(1.0, 20.0));
  REQUIRE(grid.point(2)[0] == 0.5);

  const SweepPlan lhs({{"a", -1.0, 1.0}, {"b", 0.0, 5.0}}, {SampleKind::latin_hypercube, 50, 9});
  for (int j = 0; j < 2; ++j) {  // every stratum of every parameter holds exactly one point
    std::set<long> strata;
    const SweepParameter& p = lhs.parameters()[static_cast<std::size_t>(j)];
    for (long i = 0; i < 50; ++i) {
      const double u = (lhs.point(i)[j] - p.from) / (p.to - p.from);
      REQUIRE(u >= 0.0);
      REQUIRE(u < 1.0);
      strata.insert(static_cast<long>(std::floor(u * 50)));
    }
    REQUIRE(strata.size() == 50);
  }
  const SweepPlan random({{"a", 2.0, 3.0}}, {SampleKind::random, 1000, 4});
  const SweepPlan again({{"a", 2.0, 3.0}}, {SampleKind::random, 10, 4});
  REQUIRE(random.point(7) == again.point(7));  // a point depends on (seed, index), not on the count
  double mean = 0.0;
  for (long i = 0; i < 1000; ++i) mean += random.point(i)[0] / 1000.0;
  REQUIRE(std::abs(mean - 2.5) < 0.03);  // 3.3 standard errors of a uniform's mean (0.0091)
}

TEST_CASE("log spacing: geometric grid values, log-uniform samples", "[sweep]") {
  SweepParameter c{"gains_scale", 0.1, 10.0, 13};
  c.log = true;
  const SweepPlan grid({c}, {});
  REQUIRE(grid.point(0)[0] == 0.1);
  REQUIRE(grid.point(12)[0] == 10.0);
  REQUIRE(std::abs(grid.point(6)[0] - 1.0) < 1e-15);                                  // the geometric middle
  for (long k = 1; k < 13; ++k)                                                      // a constant ratio, 10^(1/6)
    REQUIRE(std::abs(grid.point(k)[0] / grid.point(k - 1)[0] - std::pow(10.0, 1.0 / 6.0)) < 1e-13);
  const SweepPlan lhs({c}, {SampleKind::latin_hypercube, 40, 2});
  std::set<long> strata;  // one point in each of the 40 equal strata of log c
  for (long i = 0; i < 40; ++i) strata.insert(static_cast<long>(std::floor((std::log10(lhs.point(i)[0]) + 1.0) / 2.0 * 40)));
  REQUIRE(strata.size() == 40);
  c.from = 0.0;
  REQUIRE_THROWS_WITH(SweepPlan({c}, {}), Catch::Contains("from 0: expected > 0 for log spacing"));
}

TEST_CASE("keyed random streams: independent of one another, standard normals", "[sweep]") {
  KeyedRandom a(1, 0), b(1, 1), a2(1, 0);
  REQUIRE(a.next() == a2.next());
  REQUIRE(a.next() != b.next());
  KeyedRandom r(5, 3);
  double s = 0.0, s2 = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    s += x;
    s2 += x * x;
  }
  REQUIRE(std::abs(s / n) < 0.03);         // 4.2 standard errors (0.0071)
  REQUIRE(std::abs(s2 / n - 1.0) < 0.04);  // 4 standard errors of the variance (0.01)
}

TEST_CASE("a sweep spec's errors name the field", "[sweep]") {
  const std::string task = R"("task": {"task": "planar"})";
  REQUIRE_THAT(spec_error("{" + task + R"(, "parameters": [{"name": "x", "from": 0, "to": 1, "count": 2}]})"),
               Catch::Contains("field 'parameters[0].name' 'x' is unknown"));
  REQUIRE_THAT(spec_error("{" + task + R"(, "parameters": [{"name": "D", "from": 1, "to": 0, "count": 2}]})"),
               Catch::Contains("parameter 'D' range [1, 0]"));
  REQUIRE_THAT(spec_error("{" + task + R"(, "parameters": [{"name": "D", "from": 0, "to": 1, "count": -1}]})"),
               Catch::Contains("field 'parameters[0].count' -1"));
  REQUIRE_THAT(spec_error("{" + task + R"(, "parameters": [{"name": "D", "to": 1, "count": 2}]})"),
               Catch::Contains("field 'parameters[0].from' is missing"));
  REQUIRE_THAT(spec_error("{" + task + R"(, "parameters": [{"name": "mass", "from": -1, "to": 1, "count": 2}]})"),
               Catch::Contains("expected > 0 for mass"));
  REQUIRE_THAT(spec_error("{" + task + R"(, "point": "optimize", "parameters": [{"name": "D", "from": 0, "to": 1, "count": 2}]})"),
               Catch::Contains("'D' is unknown"));  // an optimisation searches the movement itself
  REQUIRE_THAT(spec_error("{" + task + R"(, "parameters": [{"name": "D", "from": 0.5, "to": 1, "count": 2, "spacing": "exp"}]})"),
               Catch::Contains("field 'parameters[0].spacing' 'exp': expected linear or log"));
  REQUIRE_THAT(spec_error("{" + task + R"(, "parameters": [{"name": "phi_1f", "from": -1, "to": 1, "count": 2, "spacing": "log"}]})"),
               Catch::Contains("field 'parameters[0].from' -1: expected > 0 for log spacing"));
  REQUIRE_THAT(spec_error(R"({"parameters": []})"), Catch::Contains("field 'task' is missing"));
  REQUIRE_THAT(spec_error("{" + task + R"(, "sample": {"kind": "lhs", "count": 0}, "parameters": [{"name": "D", "from": 0, "to": 1}]})"),
               Catch::Contains("sample count 0"));
}

TEST_CASE("a sweep on 1 and 3 threads, and one resumed after a torn record, give one table", "[sweep]") {
  const studies::SweepSpec spec = studies::parse_sweep_spec(kSpec, "spec");
  const fs::path root = fs::temp_directory_path() / ("whip_test_sweep_" + std::to_string(::getpid()));
  fs::remove_all(root);
  studies::ThreadEngine engine;
  studies::SweepRunOptions o;
  o.out_dir = (root / "one").string();
  const studies::SweepSummary one = studies::run_sweep(spec, o, engine);
  REQUIRE(one.points == 12);
  REQUIRE(one.ok == 12);
  o.out_dir = (root / "three").string();
  o.threads = 3;
  studies::run_sweep(spec, o, engine);
  REQUIRE(untimed(root / "one" / "table.csv") == untimed(root / "three" / "table.csv"));
  // The evaluation of a point is the task's own: the record's L* is WhipTask::evaluate's.
  const SweepPlan plan(spec.parameters, spec.sample);
  const nlohmann::json rec = studies::run_sweep_point(spec, plan, 5);
  REQUIRE(rec["values"][0] == plan.point(5)[0]);
  const studies::TaskSetup setup = studies::make_task(spec.task);
  Eigen::VectorXd x = spec.base;  // phi_1i, phi_2i, phi_1f, phi_2f, D
  x[2] = plan.point(5)[0];
  x[4] = plan.point(5)[1];
  REQUIRE(rec["L_star"].get<double>() == setup.task->evaluate(x).L_star);

  // Keep 4 records and a torn fifth, as a kill would leave them.
  const fs::path shard = root / "three" / "records" / "r0-w0-a1.jsonl";
  fs::remove_all(root / "three" / "records");
  fs::remove(root / "three" / "table.csv");
  fs::create_directories(shard.parent_path());
  {
    std::ofstream out(shard);
    std::istringstream all(read(root / "one" / "records" / "r0-w0-a1.jsonl"));
    std::string line;
    for (int i = 0; i < 4 && std::getline(all, line); ++i) out << line << "\n";
    std::getline(all, line);
    out << line.substr(0, line.size() / 2);  // torn
  }
  REQUIRE_THROWS_WITH(studies::merge_sweep((root / "three").string()), Catch::Contains("8 of 12 points have no record"));
  o.resume = false;
  REQUIRE_THROWS_WITH(studies::run_sweep(spec, o, engine), Catch::Contains("expected resume"));
  o.resume = true;
  const studies::SweepSummary resumed = studies::run_sweep(spec, o, engine);
  REQUIRE(resumed.skipped == 4);
  REQUIRE(resumed.points == 12);
  REQUIRE(untimed(root / "one" / "table.csv") == untimed(root / "three" / "table.csv"));
  REQUIRE(resumed.L_min == one.L_min);

  // --limit: chunks of 5 points, each resumed, until the table is written; the same table.
  studies::SweepRunOptions chunk;
  chunk.out_dir = (root / "chunks").string();
  chunk.limit = 5;
  const studies::SweepSummary first = studies::run_sweep(spec, chunk, engine);
  REQUIRE(first.remaining == 7);
  REQUIRE(first.ok + first.failed == 5);
  REQUIRE_FALSE(fs::exists(root / "chunks" / "table.csv"));
  chunk.resume = true;
  REQUIRE(studies::run_sweep(spec, chunk, engine).remaining == 2);
  const studies::SweepSummary last = studies::run_sweep(spec, chunk, engine);
  REQUIRE(last.remaining == 0);
  REQUIRE(last.skipped == 10);
  REQUIRE(untimed(root / "one" / "table.csv") == untimed(root / "chunks" / "table.csv"));
  chunk.limit = -1;
  REQUIRE_THROWS_WITH(studies::run_sweep(spec, chunk, engine), Catch::Contains("limit -1: expected an integer >= 0"));
  fs::remove_all(root);
}

TEST_CASE("motor noise: angle and duration draws depend on (seed, point index) alone", "[sweep]") {
  // noise on every angle, noise_duration on D; a grid over noise x noise_duration x draw.
  const auto spec_of = [](const std::string& levels, int seed) {
    return studies::parse_sweep_spec(
        R"({"task": {"task": "planar", "whip": "fitted", "duration": 0.4}, "base": "thesis", "seed": )" +
            std::to_string(seed) + R"(, "parameters": [)" + levels + R"(, {"name": "draw", "from": 1, "to": 50, "count": 50}]})",
        "noise spec");
  };
  const auto spec = spec_of(R"({"name": "noise", "from": 0.01, "to": 0.02, "count": 2},
                               {"name": "noise_duration", "from": 0.0, "to": 0.01, "count": 2})",
                            7);
  const SweepPlan plan(spec.parameters, spec.sample);
  REQUIRE(plan.size() == 200);
  const studies::TaskSetup setup = studies::make_task(spec.task);
  const auto movement = [&](const studies::SweepSpec& s, const SweepPlan& p, long i) {
    return studies::sweep_point_movement(s, p, *setup.task, p.point(i), i);
  };
  const Eigen::VectorXd& base = spec.base;
  // Point order: noise slowest, then noise_duration, then draw. Index i: noise 0.01, D noise 0;
  // 50 + i: noise 0.01, D noise 0.01; 100 + i: noise 0.02, D noise 0.
  double sum = 0.0, sum2 = 0.0;
  for (long i = 0; i < 50; ++i) {
    const Eigen::VectorXd a = movement(spec, plan, i), b = movement(spec, plan, 50 + i);
    REQUIRE(a == movement(spec, plan, i));  // the same point twice: the same draw
    REQUIRE(a[4] == base[4]);               // no duration noise at noise_duration 0
    REQUIRE(a.head<4>() != base.head<4>());
    REQUIRE(b[4] != base[4]);
    const double z = (b[4] - base[4]) / 0.01;  // the duration's standard normal
    sum += z;
    sum2 += z * z;
    // Point 100 + i has the stream of index 100 + i: twice the noise of the same normal
    // draws as a spec whose index 100 + i is at noise 0.01.
    const Eigen::VectorXd c = movement(spec, plan, 100 + i);
    const auto low = spec_of(R"({"name": "noise", "from": 0.005, "to": 0.01, "count": 2},
                                {"name": "noise_duration", "from": 0.0, "to": 0.01, "count": 2})",
                             7);
    const SweepPlan low_plan(low.parameters, low.sample);
    const Eigen::VectorXd c1 = movement(low, low_plan, 100 + i);
    for (int j = 0; j < 4; ++j) REQUIRE(c[j] - base[j] == Approx(2.0 * (c1[j] - base[j])).epsilon(1e-12));
    // Another seed: other draws.
    const auto other = spec_of(R"({"name": "noise", "from": 0.01, "to": 0.02, "count": 2},
                                  {"name": "noise_duration", "from": 0.0, "to": 0.01, "count": 2})",
                               8);
    REQUIRE(movement(other, SweepPlan(other.parameters, other.sample), i) != a);
  }
  // Angle draws come first, so the angles at D-noise 0.01 equal those of the same index without it.
  // Index 60 there: noise 0.02 and no duration noise; here: noise 0.01 and D noise 0.01.
  const auto angles_only = spec_of(R"({"name": "noise", "from": 0.01, "to": 0.02, "count": 2})", 7);
  const SweepPlan ao_plan(angles_only.parameters, angles_only.sample);
  const Eigen::VectorXd ao = movement(angles_only, ao_plan, 60), here = movement(spec, plan, 60);
  REQUIRE(ao[4] == base[4]);
  for (int j = 0; j < 4; ++j) REQUIRE(ao[j] - base[j] == Approx(2.0 * (here[j] - base[j])).epsilon(1e-12));
  REQUIRE(std::abs(sum / 50) < 0.6);         // 4.2 standard errors of a standard normal's mean
  REQUIRE(std::abs(sum2 / 50 - 1.0) < 0.85);  // 4 standard errors of its variance
  // The spec's checks: noise_duration >= 0.
  REQUIRE_THROWS_AS(spec_of(R"({"name": "noise_duration", "from": -0.01, "to": 0.01, "count": 2})", 7), InputError);
}

TEST_CASE("stiffness_scale: K by c, B by c (proportional) or by sqrt(c) (constant-ratio)", "[sweep]") {
  const auto spec_of = [](const std::string& kind, const std::string& rule) {
    return studies::parse_sweep_spec(R"({"task": {"task": ")" + kind + R"(", "duration": 0.4}, "base": "thesis", )" + rule +
                                         R"("parameters": [{"name": "stiffness_scale", "from": 0.25, "to": 4, "count": 3, "spacing": "log"}]})",
                                     "impedance spec");
  };
  for (const std::string kind : {"planar", "spatial"}) {
    for (const std::string rule : {"", R"("damping_rule": "proportional", )", R"("damping_rule": "constant-ratio", )"}) {
      const studies::SweepSpec spec = spec_of(kind, rule);
      const SweepPlan plan(spec.parameters, spec.sample);
      REQUIRE(plan.size() == 3);
      REQUIRE(plan.point(2)[0] == Approx(4.0).epsilon(1e-14));
      const studies::TaskSetup base = studies::make_task(spec.task);
      const studies::TaskSetup four = studies::make_task(studies::sweep_point_task(spec, plan, plan.point(2)));
      const ImpedanceGains& g0 = base.task->options().gains;
      const ImpedanceGains& g4 = four.task->options().gains;
      const double b_factor = spec.damping_rule == studies::DampingRule::constant_ratio ? 2.0 : 4.0;
      REQUIRE((spec.damping_rule == studies::DampingRule::constant_ratio) == (rule.find("constant") != std::string::npos));
      REQUIRE(g0.K.norm() > 0.0);
      REQUIRE((g4.K - 4.0 * g0.K).norm() <= 1e-12 * g0.K.norm());
      REQUIRE((g4.B - b_factor * g0.B).norm() <= 1e-12 * g0.B.norm());
    }
  }
  REQUIRE(studies::damping_scale(studies::DampingRule::proportional, 4.0) == 4.0);
  REQUIRE(studies::damping_scale(studies::DampingRule::constant_ratio, 4.0) == 2.0);
}

TEST_CASE("impedance spec errors name the field: damping_rule, optimizer.polish", "[sweep]") {
  const std::string head = R"({"task": {"task": "planar"}, "point": "optimize", )";
  const std::string c = R"("parameters": [{"name": "stiffness_scale", "from": 0.1, "to": 10, "count": 3, "spacing": "log"}]})";
  REQUIRE(spec_error(head + R"("damping_rule": "constant-ratio", )" + c) == "no error");
  REQUIRE_THAT(spec_error(head + R"("damping_rule": "sqrt", )" + c),
               Catch::Contains("field 'damping_rule' damping rule 'sqrt': expected proportional or constant-ratio"));
  REQUIRE_THAT(spec_error(head + R"("damping_rule": 2, )" + c), Catch::Contains("field 'damping_rule' 2: expected a string"));
  REQUIRE_THAT(spec_error(head + R"("damping_rule": "proportional", "parameters": [{"name": "gains_scale", "from": 0.1, "to": 10, "count": 3}]})"),
               Catch::Contains("field 'damping_rule' is given but no parameter is stiffness_scale"));
  REQUIRE_THAT(spec_error(head + R"("parameters": [{"name": "stiffness_scale", "from": 0, "to": 10, "count": 3}]})"),
               Catch::Contains("expected > 0 for stiffness_scale"));
  REQUIRE_THAT(spec_error(head + R"("optimizer": {"polish": {"algorithm": "bobyqa"}}, )" + c),
               Catch::Contains("field 'optimizer.polish.evals' 0: expected an integer >= 1"));
  REQUIRE_THAT(spec_error(head + R"("optimizer": {"polish": {"evals": 5}}, )" + c),
               Catch::Contains("field 'optimizer.polish.algorithm' is missing"));
  REQUIRE_THAT(spec_error(head + R"("optimizer": {"polish": {"algorithm": "newton", "evals": 5}}, )" + c),
               Catch::Contains("field 'optimizer.polish' polish algorithm 'newton' is unknown"));
  REQUIRE_THAT(spec_error(head + R"("optimizer": {"polish": {"algorithm": "bobyqa", "evals": 5, "x": 1}}, )" + c),
               Catch::Contains("field 'optimizer.polish.x' is unknown"));
}

TEST_CASE("an optimize point with a polish: DIRECT-L then the local method, as minimize_and_polish", "[sweep]") {
  const studies::SweepSpec spec = studies::parse_sweep_spec(
      R"({"task": {"task": "planar", "duration": 0.4}, "point": "optimize", "damping_rule": "constant-ratio",
          "optimizer": {"algorithm": "direct-l", "evals": 12, "polish": {"algorithm": "bobyqa", "evals": 8}},
          "parameters": [{"name": "stiffness_scale", "from": 2, "to": 2, "count": 1}]})",
      "polish spec");
  const SweepPlan plan(spec.parameters, spec.sample);
  const nlohmann::json rec = studies::run_sweep_point(spec, plan, 0);
  REQUIRE(rec["ok"] == true);
  REQUIRE(rec["polish_evaluations"].get<int>() == 8);
  REQUIRE(rec["evaluations"].get<int>() == 20);
  // The same optimisation by hand: the task at K x 2, B x sqrt(2), minimize_and_polish.
  studies::TaskSetupOptions t = spec.task;
  t.stiffness_scale = 2.0;
  t.damping_scale = std::sqrt(2.0);
  const studies::TaskSetup setup = studies::make_task(t);
  studies::TaskOptimizationOptions o;
  o.optimizer = spec.optimizer;
  o.polish = spec.polish;
  const studies::TaskOptimization r = studies::optimize_task(*setup.task, o);
  REQUIRE(rec["L_star"].get<double>() == r.best.L_star);
  REQUIRE(r.result.best_value <= r.result.global.best_value);
}
