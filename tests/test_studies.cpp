// The studies (apps/studies/) called as library functions, with no process and
// no command line: the energy study, work-precision, spectrum, decay fit,
// identification, the landscape statistics, the table C.1 assembly and the
// whip task's run. Independent evidence beside each: the thesis's findings
// (ch. 4's bounded N = 1 and drifting N >= 5, table 6.1's k and b, table 7.5's
// optimum), the linear modes, or a closed relation between the outputs.
#include <catch2/catch.hpp>
#include <unistd.h>

#include <string>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "core/io/provenance.hpp"
#include "apps/studies/decay_study.hpp"
#include "apps/studies/energy_study.hpp"
#include "apps/studies/evaluation_log.hpp"
#include "apps/studies/identification.hpp"
#include "apps/studies/landscape_study.hpp"
#include "apps/studies/optimizer_comparison.hpp"
#include "apps/studies/spectrum_study.hpp"
#include "apps/studies/task_study.hpp"
#include "apps/studies/work_precision_study.hpp"
#include "core/error.hpp"
#include "core/presets.hpp"
#include "optimize/thesis_data.hpp"

using namespace whip;

namespace {

std::filesystem::path scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("whip_test_studies_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

// The planar task on the short whip, cut to `duration` for speed.
studies::TaskSetupOptions short_task(double duration) {
  studies::TaskSetupOptions o;
  o.model = studies::preset_task_model("short", TaskKind::planar);
  o.duration = duration;
  return o;
}

}  // namespace

TEST_CASE("energy study: N = 1 stays bounded, N = 5 drifts upward under semi-implicit Euler (ch. 4)", "[studies]") {
  studies::EnergyStudyOptions o;
  o.method = studies::EnergyMethod::release;
  o.node_counts = {1, 5};
  o.duration = 20.0;
  o.integrator.dt = 1e-3;  // the drift is first order in h: at 1e-3 it is 10x that at 1e-4
  int seen = 0;
  const studies::EnergyStudyResult r = studies::run_energy_study(o, [&](const studies::EnergyRun&) { ++seen; });
  REQUIRE(seen == 2);
  REQUIRE(r.all_ok());
  REQUIRE(r.runs.size() == 2);
  const studies::EnergyRun& one = r.runs[0];
  const studies::EnergyRun& five = r.runs[1];
  // E0 of the straight chain at 0.3 rad: -m g l cos(0.3) for N = 1 (docs/energy-study.md: -0.093719 J).
  REQUIRE(one.E0 == Approx(-0.1 * 9.81 * 0.1 * std::cos(0.3)).epsilon(1e-12));
  REQUIRE(std::abs(one.trend_rel) < 3.0 * one.trend_stderr_rel);  // no trend: bounded
  REQUIRE(one.max_dev_rel < 1e-3);
  REQUIRE(five.trend_rel > 0.0);                               // upward
  REQUIRE(five.trend_rel > 20.0 * five.trend_stderr_rel);      // far outside the noise
  REQUIRE(five.steps == 20000);
}

TEST_CASE("energy study: bad options name the quantity", "[studies]") {
  studies::EnergyStudyOptions o;
  o.node_counts = {1};
  o.amplitude = 0.01;  // a pulse option with the release method
  REQUIRE_THROWS_AS(studies::run_energy_study(o), InputError);
  REQUIRE_THROWS_WITH(studies::parse_energy_method("kick"), Catch::Contains("method 'kick'"));
}

TEST_CASE("work-precision study: orders, the reference, the cheapest run and the baseline", "[studies]") {
  studies::WorkPrecisionStudyOptions o;
  o.c.nodes = 3;
  o.c.duration = 0.5;
  o.labels = {"semi-implicit-euler", "rk4"};
  o.dts = {1e-3, 1e-4};
  o.reference_dt = 5e-5;
  o.repeats = 1;
  o.target = 1e-6;
  const studies::WorkPrecisionStudyResult r = studies::run_work_precision_study(o);
  REQUIRE(r.runs.size() == 4);
  REQUIRE(r.discrepancy < 1e-9);  // RK4 at 5e-5 against CVODE Adams at rtol 1e-13
  const WorkPrecisionRun& euler_coarse = r.runs[0];
  const WorkPrecisionRun& euler_fine = r.runs[1];
  const WorkPrecisionRun& rk4_coarse = r.runs[2];
  // First order: a tenth of the step, about a tenth of the error.
  REQUIRE(euler_coarse.tip_error / euler_fine.tip_error == Approx(10.0).epsilon(0.3));
  REQUIRE(rk4_coarse.tip_error < 1e-3 * euler_coarse.tip_error);
  REQUIRE(r.baseline == 1);          // semi-implicit Euler at 1e-4
  REQUIRE(r.cheapest.size() == 2);
  REQUIRE(r.cheapest[0] == -1);      // Euler reaches 1e-6 m with neither step
  // RK4 reaches it (the cheapest of its runs is chosen by wall time, so either one).
  REQUIRE((r.cheapest[1] == 2 || r.cheapest[1] == 3));
  REQUIRE(r.runs[static_cast<std::size_t>(r.cheapest[1])].tip_error <= o.target);
  REQUIRE(r.best == r.cheapest[1]);
  const auto csv = scratch_dir("wp") / "wp.csv";
  std::filesystem::create_directories(csv.parent_path());
  studies::write_work_precision_csv(csv.string(), r.runs);
  std::ifstream in(csv);
  const long lines = std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
  REQUIRE(lines == 6);  // provenance + header + 4 runs
}

TEST_CASE("spectrum study: each damping's dominant peak is the lowest linear mode (5.2.2)", "[studies]") {
  ModelConfig base;
  base.whip = WhipSpec::uniform(3, 0.1, 0.02, 0.05, 0.001);
  studies::SpectrumStudyOptions o;
  o.runs = studies::damping_runs(base, {}, true);  // b x 0, 1/2, 1
  REQUIRE(o.runs.size() == 3);
  REQUIRE(o.runs[1].damping == Approx(0.0005));
  o.runs.erase(o.runs.begin() + 1);
  o.experiment.duration = 60.0;
  o.experiment.padded_length = 1 << 17;
  const std::vector<studies::SpectrumRun> runs = studies::run_spectrum_study(o);
  REQUIRE(runs.size() == 2);
  for (const studies::SpectrumRun& run : runs) {
    const auto& lowest = run.result.analysis.mode_peaks.at(0);
    REQUIRE(lowest.peak.has_value());
    // The lowest mode's peak within a tenth of the raw bin 1/40 s of the linear theory.
    REQUIRE(std::abs(lowest.peak->frequency_hz - lowest.theory_hz) < 0.1 / 40.0);
  }
  REQUIRE_THROWS_AS(studies::damping_runs(base, {-1.0}, false), InputError);
}

TEST_CASE("decay study: eq. 6.1 fitted to the released fitted whip matches its lowest mode (figure 6-5)", "[studies]") {
  studies::DecayStudyOptions o;
  o.model = preset("fitted");
  o.experiment.duration = 10.0;
  const studies::DecayStudyResult d = studies::run_decay_study(o);
  const double length = std::accumulate(o.model.whip.length.begin(), o.model.whip.length.end(), 0.0);
  REQUIRE(d.whip_length == Approx(length));
  REQUIRE(d.tip_offset == Approx(0.2).epsilon(1e-12));  // the default: the tip 0.2 m out
  REQUIRE(d.result.fit.converged);
  REQUIRE(d.result.fit.fit.frequency_hz == Approx(d.result.linear_frequency_hz).epsilon(0.01));
  REQUIRE(d.result.fit.fit.decay_time() == Approx(d.result.linear_decay_time_s).epsilon(0.1));
  o.angle = 0.1;
  o.tip_offset = 0.2;
  REQUIRE_THROWS_AS(studies::run_decay_study(o), InputError);
}

TEST_CASE("identification: table 6.1's k and b from the lowest mode, for one N and a sweep (ch. 6)", "[studies]") {
  const ModelConfig fitted = preset("fitted");
  const double length = std::accumulate(fitted.whip.length.begin(), fitted.whip.length.end(), 0.0);
  const double mass = std::accumulate(fitted.whip.mass.begin(), fitted.whip.mass.end(), 0.0);
  studies::IdentificationOptions o;
  o.target.frequency_hz = 0.45;  // the thesis's measured lowest mode
  o.target.decay_time_s = 29.24;
  o.target.total_length = length;
  o.target.total_mass = mass;
  o.node_counts = {fitted.whip.nodes(), fitted.whip.nodes() + 1};
  const std::vector<studies::Identification> r = studies::run_identification(o);
  REQUIRE(r.size() == 2);
  REQUIRE(r[0].nodes == fitted.whip.nodes());
  REQUIRE(r[0].fit.converged);
  // Table 6.1 gives k and b to three decimals.
  REQUIRE(std::abs(r[0].fit.stiffness - fitted.whip.stiffness.back()) < 5e-4);
  REQUIRE(std::abs(r[0].fit.damping - fitted.whip.damping.back()) < 5e-4);
  REQUIRE(r[1].fit.converged);
  REQUIRE(r[1].fit.stiffness < r[0].fit.stiffness);  // k falls with N
  o.target.frequency_hz = 0.44;                       // below the k = 0 frequency: no solution, reported
  o.node_counts = {fitted.whip.nodes()};
  REQUIRE_FALSE(studies::run_identification(o)[0].fit.converged);
}

TEST_CASE("evaluation log: what optimize_task writes, the reader reads; the statistics follow", "[studies]") {
  const auto dir = scratch_dir("log");
  {
    studies::EvaluationLogWriter log(dir.string(), {"a", "b"}, make_provenance("test settings"));
    EvaluationRecord rec;
    rec.params = Eigen::Vector2d(1.0, 2.0);
    for (int i = 1; i <= 3; ++i) {
      rec.index = i;
      rec.params[0] = 0.5 * i;
      rec.value = 0.01 * i;
      rec.ok = i != 2;
      rec.phase = i == 3 ? "polish-1" : "global";
      log.append(rec);
    }
    log.commit();
  }
  const EvaluationLog read = studies::read_evaluations_csv(dir.string());  // the directory finds evaluations.csv
  REQUIRE(read.names == std::vector<std::string>{"a", "b"});
  REQUIRE(read.size() == 3);
  REQUIRE(read.params[2][0] == 1.5);
  REQUIRE_FALSE(read.ok[1]);
  const SampleStatistics s = studies::statistics_from_log(dir.string(), 0.05);
  REQUIRE(s.samples == 2);  // the failed row is left out
  REQUIRE(s.parameters[0].mean == Approx(1.0));
}

TEST_CASE("landscape study: table 7.4's grid, the damping sweep and its statistics", "[studies]") {
  studies::LandscapeStudyOptions o;
  o.task = short_task(1.5);
  o.statistics = studies::statistics_from_ranges("thesis");
  o.step = 0.3;
  o.threads = 2;
  o.dampings = {0.005, 0.0001};
  const studies::LandscapeStudyResult r = studies::run_landscape_study(o);
  // Table 7.4's two most dispersed parameters: phi_1i and phi_2i.
  REQUIRE(r.names[static_cast<std::size_t>(r.grid.axis_a)] == "phi_1i");
  REQUIRE(r.names[static_cast<std::size_t>(r.grid.axis_b)] == "phi_2i");
  REQUIRE(r.runs.size() == 2);
  for (const studies::LandscapeRun& run : r.runs) {
    const auto& L = run.result.L;
    REQUIRE(L.size() == r.grid.size());
    REQUIRE(run.L_min == *std::min_element(L.begin(), L.end()));
    REQUIRE(run.L_min <= run.L_mean);
    REQUIRE(run.L_mean <= run.L_max);
    REQUIRE(run.argmin[r.grid.axis_a] == r.grid.point(run.result.argmin)[r.grid.axis_a]);
  }
  REQUIRE(r.runs[0].model.find("damping 0.005") != std::string::npos);
  REQUIRE(r.runs[0].L_min != r.runs[1].L_min);  // the damping changes the landscape
  o.slice = studies::LandscapeSlice{};
  REQUIRE_THROWS_AS(studies::run_landscape_study(o), InputError);  // statistics and a slice
}

TEST_CASE("table C.1 assembly: per (whip, algorithm) summaries over seeds, beside the thesis", "[studies]") {
  studies::ComparisonStudyOptions o;
  o.task = short_task(1.0);
  o.whips = {"short"};
  o.algorithms = {"direct-l", "isres"};
  o.evaluations = 8;
  o.seeds = 2;
  o.threads = 2;
  const studies::ComparisonStudyResult r = studies::run_comparison_study(o);
  REQUIRE(r.runs.size() == 3);  // DIRECT-L once (deterministic), ISRES twice
  REQUIRE(r.total_evaluations == 24);
  const ValueSummary& isres = r.table.at("short").at("isres");
  REQUIRE(isres.n == 2);
  std::vector<double> best;
  for (const auto& run : r.runs)
    if (run.algorithm == "isres") best.push_back(run.result.best_value);
  REQUIRE(isres.mean == Approx((best[0] + best[1]) / 2));
  REQUIRE(isres.min == std::min(best[0], best[1]));
  REQUIRE(r.table.at("short").at("direct-l").n == 1);
  REQUIRE(r.thesis.at("short").count("isres") == 1);  // table C.1 itself, embedded
  const auto dir = scratch_dir("compare");
  studies::write_comparison_files(dir.string(), o, r);
  std::ifstream md(dir / "table.md");
  std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  char cell[32];
  std::snprintf(cell, sizeof cell, "(%.4f)", r.thesis.at("short").at("isres"));
  REQUIRE(text.find(cell) != std::string::npos);
}

TEST_CASE("task run: table 7.5's optimum on the fitted whip, and an optimisation with its log", "[studies]") {
  studies::TaskSetupOptions o;
  o.model = studies::fitted_task_model(TaskKind::planar);
  const studies::TaskSetup s = studies::make_task(o);
  REQUIRE(s.model->summary.arm_dof == 2);
  const ThesisOptimum opt = thesis_optimum("planar", "fitted");
  const studies::TaskRun run = studies::evaluate_task(*s.task, opt.params_vector());
  REQUIRE(run.evaluation.ok);
  REQUIRE(std::abs(run.evaluation.L_star - opt.L_star) < 0.002);  // the planar task's tolerance
  // The default target: 0.01 m beyond full reach along +x.
  REQUIRE(s.task->options().target.y() == 0.0);
  REQUIRE(s.task->options().target.x() > 0.0);

  studies::TaskSetupOptions bad = o;
  bad.duration = 0.0;
  REQUIRE_THROWS_WITH(studies::make_task(bad), Catch::StartsWith("duration 0"));

  const auto dir = scratch_dir("optimize");
  studies::TaskOptimizationOptions oo;
  oo.optimizer.max_evaluations = 6;
  oo.out_dir = dir.string();
  const studies::TaskSetup quick = studies::make_task(short_task(1.0));
  int calls = 0;
  const studies::TaskOptimization r = studies::optimize_task(*quick.task, oo, [&](int, double) { ++calls; });
  REQUIRE(calls == r.result.evaluations());
  const EvaluationLog log = studies::read_evaluations_csv((dir / "evaluations.csv").string());
  REQUIRE(static_cast<int>(log.size()) == r.result.evaluations());
  REQUIRE(r.result.best_value == *std::min_element(log.values.begin(), log.values.end()));
  REQUIRE(r.best.L_star == r.result.best_value);  // the optimum re-evaluated gives the same L*
  REQUIRE(std::filesystem::exists(dir / "best.json"));
}
