// The work-precision study (`whip integrators`) on a small, short case.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "core/error.hpp"
#include "integrators/work_precision.hpp"

using namespace whip;

TEST_CASE("work-precision runs: statistics, energy and tip errors, cheapest run", "[integrators][work-precision]") {
  WorkPrecisionCase c;
  c.nodes = 3;
  c.duration = 0.5;
  const Model model = work_precision_model(c);
  REQUIRE(model.nv == 3);
  const WorkPrecisionRun ref = run_work_precision(model, c, work_precision_config("rk4", 1e-4, 0, 0), 1);
  REQUIRE(ref.ok);
  std::vector<WorkPrecisionRun> runs;
  for (double h : {1e-2, 1e-3}) {
    WorkPrecisionRun r = run_work_precision(model, c, work_precision_config("rk4", h, 0, 0), 2);
    REQUIRE(r.ok);
    r.tip_error = (r.tip - ref.tip).norm();
    CHECK(r.stats.steps == std::lround(c.duration / h));
    CHECK(r.stats.evaluations == 4 * r.stats.steps);
    CHECK(r.repeats >= 1);
    CHECK(r.wall_s > 0.0);
    runs.push_back(r);
  }
  // RK4 is fourth order: 10x smaller steps, ~1e4x smaller errors.
  CHECK(runs[1].tip_error < 1e-3 * runs[0].tip_error);
  CHECK(runs[1].max_energy_error < 1e-3 * runs[0].max_energy_error);
  // |E0| is dominated by the gravity datum at the pivot: the dynamic energy is smaller.
  CHECK(runs[0].max_energy_error_rel > 0.0);
  CHECK(runs[0].max_energy_error_dynamic > runs[0].max_energy_error_rel);
  WorkPrecisionRun cv = run_work_precision(model, c, work_precision_config("cvode-adams", 0, 1e-10, 1e-12), 1);
  REQUIRE(cv.ok);
  cv.tip_error = (cv.tip - ref.tip).norm();
  CHECK(cv.tip_error < 1e-8);  // the reference, cross-checked
  CHECK(cv.config.options.adams);
  runs.push_back(cv);
  CHECK(cheapest_reaching(runs, "rk4", 1.0) >= 0);
  CHECK(cheapest_reaching(runs, "rk4", 0.0) == -1);
  CHECK(cheapest_reaching(runs, "cvode-adams", 1e-6) == 2);
  CHECK(cheapest_reaching(runs, "symplectic", 1.0) == -1);
  CHECK_THROWS_AS(work_precision_config("cvode", 0, 1e-6, 1e-8), InputError);
  CHECK_THROWS_AS(work_precision_config("euler", 1e-3, 0, 0), InputError);
}
