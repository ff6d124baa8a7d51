// The work-precision study (`whip integrators`): chapter 4's release case run
// by every scheme at several step sizes (CVODE: tolerances), each run's tip
// error at T against a converged reference (RK4 at a tiny step), itself
// cross-checked against CVODE Adams at a tight tolerance; then the cheapest run
// of each scheme reaching a tip accuracy, and the semi-implicit Euler baseline.
// integrators/work_precision.hpp runs one configuration.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "integrators/work_precision.hpp"

namespace whip::studies {

// The scheme labels, in the study's default order.
const std::vector<std::string>& work_precision_labels();
// Per-scheme default steps: 1-2-5 sequences that divide T = 3 s.
std::vector<double> default_work_precision_steps(const std::string& label);

struct WorkPrecisionStudyOptions {
  WorkPrecisionCase c;                          // N = 10, T = 3 s release case
  std::vector<std::string> labels = work_precision_labels();
  std::vector<double> dts;                      // every fixed-step scheme; empty: per-scheme defaults
  std::vector<double> rtols = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12};
  double atol_ratio = 1e-2;                     // CVODE atol = this x rtol
  double reference_dt = 1e-5;                   // RK4 reference step
  double reference_rtol = 1e-13;                // its CVODE Adams cross-check
  double target = 1e-6;                         // tip accuracy [m] of the summary
  double baseline_dt = 1e-4;                    // the semi-implicit Euler baseline's step
  int repeats = 3;                              // timed runs per configuration, best taken
};

struct WorkPrecisionStudyResult {
  WorkPrecisionRun reference, cross_check;
  double discrepancy = 0.0;  // |reference tip - cross-check tip| [m]
  std::vector<WorkPrecisionRun> runs;
  std::vector<int> cheapest;  // per label (options order): the cheapest run reaching the target, or -1
  int best = -1;              // the cheapest of those, or -1
  int baseline = -1;          // the semi-implicit Euler run at baseline_dt, or -1
};

// Throws InputError for bad options (naming the quantity) and NumericalError
// when the reference or its cross-check fails. `on_run` sees each run (its
// tip_error set) as it completes; `on_reference` the reference pair first.
WorkPrecisionStudyResult run_work_precision_study(
    const WorkPrecisionStudyOptions& options, const std::function<void(const WorkPrecisionRun&)>& on_run = {},
    const std::function<void(const WorkPrecisionStudyResult&)>& on_reference = {});

// The CSV of the runs: one row per run (integrator, dt, rtol, atol, status,
// statistics, wall_s, energy errors, tip, tip_error).
void write_work_precision_csv(const std::string& path, const std::vector<WorkPrecisionRun>& runs);

}  // namespace whip::studies
