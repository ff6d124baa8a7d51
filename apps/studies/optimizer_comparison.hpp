// Thesis appendix C (`whip compare-optimizers`, table C.1): several NLopt
// algorithms with the same evaluation budget on the planar task for several
// whips, the stochastic algorithms over several seeds, summarised as mean +-
// sd per (whip, algorithm) beside the thesis's table C.1. The independent runs
// go to the point runner; each run's result depends only on its (whip,
// algorithm, seed).
#pragma once
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "apps/studies/task_study.hpp"
#include "optimize/compare.hpp"

namespace whip::studies {

struct ComparisonStudyOptions {
  TaskSetupOptions task;  // kind, integrator, timing, target; the model is replaced per whip
  std::vector<std::string> whips = {"short", "medium", "long"};  // presets
  std::vector<std::string> algorithms = {"esch", "direct-l", "ags", "isres"};
  int evaluations = 600;   // per run
  int seeds = 5;           // per stochastic algorithm
  unsigned first_seed = 0;
  int threads = 0;         // <= 0: all cores
  // The model of preset `whip` (default: the preset on the task's arm).
  std::function<ModelConfig(const std::string& whip)> model_for_whip;
  // (evaluations done, of total; runs done, of total runs), under a lock.
  std::function<void(long done, long total, int runs_done, int runs)> progress;
};

// Table C.1 (embedded from data/thesis/table_c_1.json): thesis[whip][algorithm].
using ThesisTableC1 = std::map<std::string, std::map<std::string, double>>;
ThesisTableC1 thesis_table_c1();

struct ComparisonStudyResult {
  std::vector<ComparisonRun> runs;
  std::map<std::string, std::map<std::string, ValueSummary>> table;  // [whip][algorithm] over the seeds
  ThesisTableC1 thesis;
  std::vector<std::string> parameter_names;
  long total_evaluations = 0;
  int threads = 1;
  double wall_s = 0.0;
};

// Runs every job with `max_evaluations` on the point runner (point_runner.hpp),
// the costliest first, on `threads` threads (<= 0: all cores); runs[i] belongs
// to jobs[i]. `on_evaluation` (job index, record) is called under a lock after
// each evaluation of any job.
std::vector<ComparisonRun> run_comparison(const std::vector<ComparisonJob>& jobs, int max_evaluations, int threads,
                                          const std::function<void(int, const EvaluationRecord&)>& on_evaluation = {});

// Throws InputError for bad options (naming the quantity).
ComparisonStudyResult run_comparison_study(const ComparisonStudyOptions& options);

// A table cell: "-" (no runs), the mean, or "mean ± sd" (stochastic, several seeds).
std::string comparison_cell(const ValueSummary& summary, bool stochastic);

// The files of `--out DIR`: convergence.csv (best-so-far per evaluation),
// runs.csv (one row per run) and table.md (the table with the thesis's values).
void write_comparison_files(const std::string& dir, const ComparisonStudyOptions& options,
                            const ComparisonStudyResult& result);

}  // namespace whip::studies
