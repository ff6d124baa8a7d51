// Tapered whips (issue 19): core/taper.hpp's masses and stiffness rules, the
// sweep's `taper` parameter and "taper_stiffness" field, and the sweep's
// optimize points carrying the objective.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "apps/studies/sweep_study.hpp"
#include "core/error.hpp"
#include "core/presets.hpp"
#include "core/taper.hpp"
#include "optimize/sweep_sample.hpp"

using namespace whip;

namespace {

std::string error_of(const std::string& json) {
  try {
    studies::parse_sweep_spec(json, "spec");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("tapered whip: total mass kept, m_N / m_1 = taper, the two stiffness rules", "[taper]") {
  const WhipSpec base = preset("fitted").whip;  // table 6.1: 25 nodes of 0.012 kg
  for (const double taper : {1.0, 0.5, 0.1, 0.01, 3.0}) {
    for (const TaperStiffness rule : {TaperStiffness::uniform, TaperStiffness::mass_scaled}) {
      CAPTURE(taper, to_string(rule));
      const WhipSpec w = tapered_whip(base, taper, rule);
      REQUIRE(w.nodes() == base.nodes());
      REQUIRE(std::abs(w.total_mass() - base.total_mass()) <= 1e-12 * base.total_mass());
      REQUIRE(w.mass.back() / w.mass.front() == Approx(taper).epsilon(1e-12));
      REQUIRE(w.length == base.length);
      for (int i = 1; i + 1 < w.nodes(); ++i)  // geometric: each ratio the same
        REQUIRE(w.mass[i + 1] / w.mass[i] == Approx(w.mass[1] / w.mass[0]).epsilon(1e-12));
      for (int i = 0; i < w.nodes(); ++i) {
        if (rule == TaperStiffness::uniform) {
          REQUIRE(w.stiffness[i] == base.stiffness[i]);
          REQUIRE(w.damping[i] == base.damping[i]);
        } else {  // k_i / m_i and b_i / m_i: the uniform whip's k / m and b / m
          REQUIRE(w.stiffness[i] / w.mass[i] == Approx(base.stiffness[i] / base.mass[i]).epsilon(1e-12));
          REQUIRE(w.damping[i] / w.mass[i] == Approx(base.damping[i] / base.mass[i]).epsilon(1e-12));
        }
      }
    }
  }
  // taper 1 is the uniform whip itself (to round-off)
  const WhipSpec same = tapered_whip(base, 1.0, TaperStiffness::mass_scaled);
  for (int i = 0; i < base.nodes(); ++i) REQUIRE(same.mass[i] == Approx(base.mass[i]).epsilon(1e-14));
  // a light tip: the tip's mass is taper times the handle's, far below the uniform node's
  const WhipSpec light = tapered_whip(base, 0.01, TaperStiffness::uniform);
  REQUIRE(light.mass.front() > 4.0 * base.mass.front());
  REQUIRE(light.mass.back() < 0.1 * base.mass.back());
  REQUIRE_THROWS_WITH(tapered_whip(base, 0.0, TaperStiffness::uniform), Catch::Contains("taper 0: expected"));
  REQUIRE_THROWS_WITH(tapered_whip(base, std::nan(""), TaperStiffness::uniform), Catch::Contains("expected a finite"));
  REQUIRE(parse_taper_stiffness("mass-scaled") == TaperStiffness::mass_scaled);
  REQUIRE_THROWS_WITH(parse_taper_stiffness("scaled"), Catch::Contains("'scaled': expected uniform or mass-scaled"));
}

TEST_CASE("sweep spec: taper_stiffness and the optimizer's objective, errors naming the field", "[taper][sweep]") {
  const std::string params = R"("parameters": [{"name": "taper", "from": 0.01, "to": 1, "count": 3, "spacing": "log"}])";
  REQUIRE_THAT(error_of(R"({"task": {"task": "planar", "taper_stiffness": "soft"}, )" + params + "}"),
               Catch::Contains("field 'task.taper_stiffness' taper stiffness rule 'soft': expected uniform or mass-scaled"));
  REQUIRE_THAT(error_of(R"({"task": {"task": "planar"}, "point": "optimize", "optimizer": {"objective": "speed"}, )" +
                        params + "}"),
               Catch::Contains("field 'optimizer.objective'"));
  const studies::SweepSpec a = studies::parse_sweep_spec(R"({"task": {"task": "planar"}, )" + params + "}", "spec");
  REQUIRE(a.taper_stiffness == TaperStiffness::uniform);
  REQUIRE(a.task.objective == TaskObjectiveKind::L_star);
  const studies::SweepSpec b = studies::parse_sweep_spec(
      R"({"task": {"task": "planar", "taper_stiffness": "mass-scaled"}, "point": "optimize",
          "optimizer": {"evals": 10, "objective": "tip-speed"}, )" + params + "}", "spec");
  REQUIRE(b.taper_stiffness == TaperStiffness::mass_scaled);
  REQUIRE(b.task.objective == TaskObjectiveKind::tip_speed);
}

TEST_CASE("sweep taper points: the whip of tapered_whip under the spec's rule, the tip speed recorded", "[taper][sweep]") {
  // Evaluate points at the thesis optimum, 0.6 s: each point's L* and peak tip speed
  // must equal those of the task built directly from tapered_whip.
  for (const std::string rule : {"uniform", "mass-scaled"}) {
    CAPTURE(rule);
    const studies::SweepSpec spec = studies::parse_sweep_spec(
        R"({"task": {"task": "planar", "whip": "fitted", "duration": 0.6, "taper_stiffness": ")" + rule +
            R"("}, "base": "thesis", "optimizer": {"objective": "tip-speed"},
            "parameters": [{"name": "taper", "from": 0.01, "to": 1, "count": 3, "spacing": "log"}]})",
        "spec");
    const SweepPlan plan(spec.parameters, spec.sample);
    double previous = -1.0;
    for (long i = 0; i < plan.size(); ++i) {
      const nlohmann::json rec = studies::run_sweep_point(spec, plan, i);
      studies::TaskSetupOptions o = spec.task;
      o.model.whip = tapered_whip(o.model.whip, plan.point(i)[0], parse_taper_stiffness(rule));
      const studies::TaskSetup setup = studies::make_task(o);
      const TaskEvaluation e = setup.task->evaluate(spec.base);
      REQUIRE(rec.at("ok").get<bool>());
      REQUIRE(rec.at("L_star").get<double>() == e.L_star);
      REQUIRE(rec.at("tip_speed_max").get<double>() == e.tip_speed_max);
      REQUIRE(e.tip_speed_max > 0.0);
      REQUIRE(e.tip_speed_max != previous);  // each taper a different whip
      previous = e.tip_speed_max;
    }
  }
}
