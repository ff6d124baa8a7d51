// One serialisation per result (issue 32): an evaluation written by to_json
// reads back as itself, an old record without the new keys still reads, every
// output carries its schema_version, and the checked-number helper's messages
// name the setting, the value and what was expected.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "core/checked_number.hpp"
#include "core/error.hpp"
#include "core/io/provenance.hpp"
#include "core/io/schema_version.hpp"
#include "optimize/result_json.hpp"
#include "optimize/signal/signal_json.hpp"

using namespace whip;

namespace {

TaskEvaluation sample_evaluation() {
  TaskEvaluation e;
  e.L_star = 0.015216168737200797;
  e.t_star = 1.2354;
  e.L_star_continuous = 0.015214704708393477;
  e.t_star_continuous = 1.23543203125;
  e.tip_at_min = Vec3(2.379784421314389, 0.0, 0.00013400112288605714);
  e.steps = 30000;
  e.tip_speed_measured = true;
  e.tip_speed_max = 61.25;
  e.t_tip_speed_max = 1.1;
  return e;
}

}  // namespace

TEST_CASE("an evaluation's JSON reads back bitwise", "[result_json]") {
  const TaskEvaluation e = sample_evaluation();
  const nlohmann::json j = to_json(e);
  const TaskEvaluation back = evaluation_from_json(nlohmann::json::parse(j.dump()));  // through the text
  REQUIRE(back.ok);
  REQUIRE(back.L_star == e.L_star);
  REQUIRE(back.t_star == e.t_star);
  REQUIRE(back.L_star_continuous == e.L_star_continuous);
  REQUIRE(back.t_star_continuous == e.t_star_continuous);
  REQUIRE(back.tip_at_min == e.tip_at_min);
  REQUIRE(back.steps == e.steps);
  REQUIRE(back.tip_speed_measured);
  REQUIRE(back.tip_speed_max == e.tip_speed_max);
  REQUIRE_FALSE(back.hit_measured);
  REQUIRE_FALSE(j.contains("hit"));
}

TEST_CASE("a failed evaluation says why, and reports no tip speed", "[result_json]") {
  TaskEvaluation e = sample_evaluation();
  e.ok = false;
  e.message = "diverged";
  e.cause = "energy balance";
  e.failure_time = 0.5;
  const nlohmann::json j = to_json(e);
  REQUIRE(j.at("message") == "diverged");
  REQUIRE(j.at("cause") == "energy balance");
  REQUIRE(j.at("failure_time") == 0.5);
  REQUIRE_FALSE(j.contains("tip_speed_max"));
  REQUIRE_FALSE(evaluation_from_json(j).ok);
}

TEST_CASE("a sweep record written before issue 32 still reads", "[result_json]") {
  // The keys sweep_study.cpp wrote then: no t_star_continuous, tip_at_min, steps.
  const auto old = nlohmann::json::parse(R"({"index": 3, "ok": true, "L_star": 0.25, "t_star": 1.5,
                                             "L_star_continuous": 0.24, "wall_s": 0.1})");
  const TaskEvaluation e = evaluation_from_json(old);
  REQUIRE(e.L_star == 0.25);
  REQUIRE(e.L_star_continuous == 0.24);
  REQUIRE(e.steps == 0);
  REQUIRE(evaluation_cells(old, false) == std::vector<std::string>{"0.25", "1.5", "0.23999999999999999", "1"});
  REQUIRE(evaluation_columns(true).size() == evaluation_cells(old, true).size());
}

TEST_CASE("the optimum keys: an unknown L* is null", "[result_json]") {
  REQUIRE(optimum_json(std::nullopt).at("L_star").is_null());
  REQUIRE(optimum_json(0.5, Eigen::Vector2d(1.0, 2.0)).at("params") == nlohmann::json({1.0, 2.0}));
  const nlohmann::json p = partial_optimum_json(std::nullopt, 3.0, true);
  REQUIRE(p.at("L_star").is_null());
  REQUIRE(p.at("tip_speed_max") == 3.0);
}

TEST_CASE("the embedded tables read through the same keys", "[result_json]") {
  const ThesisOptimum o = thesis_optimum("planar", "fitted", 1);
  const nlohmann::json j = to_json(o);
  REQUIRE(j.at("L_star") == o.L_star);
  REQUIRE(j.at("table") == o.table);
  REQUIRE(!best_known_results().empty());
}

TEST_CASE("a mode's decay time is null when undamped", "[result_json]") {
  DampedSine c;
  c.frequency_hz = 0.45;
  c.decay_rate = 0.0;
  const nlohmann::json j = to_json(c);
  REQUIRE(j.at("frequency_hz") == 0.45);
  REQUIRE(j.at("decay_time_s").is_null());
  ModalFitResult none;
  none.message = "no solution";
  const nlohmann::json f = to_json(none);
  REQUIRE(f.at("frequency_hz").is_null());
  REQUIRE(f.at("stiffness").is_null());
  REQUIRE(f.at("message") == "no solution");
}

TEST_CASE("every output carries its schema_version", "[result_json]") {
  REQUIRE(with_schema_version({{"a", 1}}).at("schema_version") == schema_version);
  const std::string line = csv_provenance_line(make_provenance("settings"));
  REQUIRE(line.rfind("# whip ", 0) == 0);
  REQUIRE(line.find(" schema_version=" + std::to_string(schema_version) + " settings=") != std::string::npos);
}

TEST_CASE("checked numbers: one line naming the setting, the value and what was expected", "[checked_number]") {
  REQUIRE(check_positive(2.5, "duration") == 2.5);
  REQUIRE(check_non_negative(0.0, "damping") == 0.0);
  REQUIRE(check_in_range(1.0, 0.0, 1.0, "noise") == 1.0);
  REQUIRE(check_finite(-3.0, "t") == -3.0);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  REQUIRE_THROWS_WITH(check_positive(0.0, "duration"), "duration 0: expected a finite number > 0");
  REQUIRE_THROWS_WITH(check_positive(inf, "duration"), "duration inf: expected a finite number > 0");
  REQUIRE_THROWS_WITH(check_non_negative(-1.0, "damping"), "damping -1: expected a finite number >= 0");
  REQUIRE_THROWS_WITH(check_finite(nan, "t"), "t nan: expected a finite number");
  REQUIRE_THROWS_WITH(check_in_range(1.5, 0.0, 1.0, "robust angle noise"),
                      "robust angle noise 1.5: expected a finite number in [0, 1]");
  REQUIRE_THROWS_AS(check_positive(nan, "x"), InputError);
}
