// The results table (docs/results.md): the best known movement of every task x
// movement family (data/movements/best_known.json) rerun, beside the thesis's
// optimum and the physical floor (the target's distance beyond full reach).
// A rerun whose L* differs from the stored one by more than the tolerance is a
// mismatch: the table is a regression test of the whole task.
#pragma once
#include <string>
#include <vector>

#include "optimize/best_known.hpp"
#include "optimize/whip_task.hpp"

namespace whip::studies {

struct ResultsRow {
  BestKnown known;
  TaskEvaluation rerun;  // at the stored step
  TaskEvaluation half;   // at half the step (when asked for)
  bool half_done = false;
  double floor = 0.0;   // max(0, |target| - full reach) [m]
  double thesis = 0.0;  // the thesis's L* for the task [m]; NaN where it has none (targets 4-6)
  bool cvode_miss = false;  // converged entry farther than converged_tolerance from its L_star_cvode
  bool mismatch = false;    // rerun failed or moved, or cvode_miss
};

struct ResultsTable {
  std::vector<ResultsRow> rows;
  int mismatches = 0;
};

// Throws InputError for a tolerance that is negative or NaN.
ResultsTable reproduce_best_known(bool half_step, double tolerance);

std::string task_label(const BestKnown& known);  // "planar fitted", "spatial T2"
// The two markdown tables: task x family, then one row per movement.
std::string results_markdown(const ResultsTable& table);
// `tables` written into FILE between its results markers (appended when absent).
void write_results_markdown(const std::string& path, const std::string& tables);

}  // namespace whip::studies
