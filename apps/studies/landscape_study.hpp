// The robustness analysis of thesis §7.5 (`whip landscape`): the statistics of
// table 7.4 for an optimisation's evaluations with L below a threshold, then L*
// on the 2-D grid over the two most dispersed parameters, the others at their
// mean (figure 7-12), optionally for several whip damping values (figure 7-13).
// Or (any task, e.g. the spatial one, which has no table 7.4) a slice through
// a given point. The grid runs on a thread pool; its values do not depend on
// the thread count.
#pragma once
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "apps/studies/task_study.hpp"
#include "optimize/landscape.hpp"

namespace whip::studies {

// A landscape continued or streamed: the first `known.L.size()` points are
// taken from `known` (a resumed CSV), not evaluated; `row(k)` is called for
// each evaluated point in grid order, as soon as every point before it is done
// (a row-ordered log).
struct LandscapeStream {
  LandscapeResult known;
  std::function<void(std::size_t k, const LandscapeResult& r)> row;
};

// Evaluates every grid point on the point runner (point_runner.hpp), on
// `threads` threads (<= 0: all cores). The values do not depend on the thread
// count. `progress(done)` is called, under a lock, after each point. SIGINT /
// SIGTERM: the points not started are skipped, the rows done in order are
// written, then Interrupted is thrown.
LandscapeResult evaluate_landscape(const WhipTask& task, const LandscapeGrid& grid, int threads,
                                   const std::function<void(std::size_t done)>& progress = {},
                                   const LandscapeStream& stream = {});

// Figure 7-13's sweep (the thesis does not give its values): 0.005, 0.001, 0.0005, 0.0001.
const std::vector<double>& default_damping_sweep();

// Table 7.4's statistics of an evaluation log (a file or the directory holding
// evaluations.csv): the evaluations with ok and L < threshold.
SampleStatistics statistics_from_log(const std::string& path, double threshold = 0.05);
// "thesis" (table 7.4, embedded) or a JSON file in data/thesis/table_7_4.json's format.
SampleStatistics statistics_from_ranges(const std::string& ranges);

// A slice through `centre` over two named parameters, each over centre +-
// half_width clipped to the task's bounds.
struct LandscapeSlice {
  Eigen::VectorXd centre;
  std::string param_a, param_b;
  double half_width = 0.1;
};

struct LandscapeStudyOptions {
  TaskSetupOptions task;                      // the whip's own damping unless `dampings` is given
  std::optional<SampleStatistics> statistics; // the grid of table 7.4's two most dispersed parameters, or
  std::optional<LandscapeSlice> slice;        // a slice (exactly one of the two)
  double step = 0.01;                         // grid step [rad or s]
  int threads = 0;                            // <= 0: all cores
  std::vector<double> dampings;               // one grid per whip damping b; empty: the model's own
  // The model for damping b (default: every node's damping set to b). The CLI
  // passes its own, so that the model description names its option.
  std::function<ModelConfig(double b)> model_for_damping;
  std::string csv_path;                       // when set: damping,<param_a>,<param_b>,L,t_star,ok, flushed per chunk
  bool resume = false;                        // continue csv_path: its complete rows are kept, not evaluated again
                                              // (its '# setting' lines must equal this run's)
  bool force = false;                         // overwrite an existing csv_path (else it is refused unless resumed)
  std::function<void(double b, std::size_t done, std::size_t total)> progress;  // under a lock, after each point
};

struct LandscapeRun {
  double damping = 0.0;
  std::string model;  // the model's description
  LandscapeResult result;
  double L_min = 0.0, L_max = 0.0, L_mean = 0.0;  // over the evaluations that did not fail
  Eigen::VectorXd argmin;                         // the grid point of L_min
  double thread_seconds_per_evaluation = 0.0;
};

struct LandscapeStudyResult {
  std::vector<std::string> names;  // the task's parameters
  LandscapeGrid grid;
  std::vector<LandscapeRun> runs;
  int threads = 1;
};

// The grid of the options (statistics or slice), checked against the task.
LandscapeGrid landscape_grid(const LandscapeStudyOptions& options);
// Throws InputError for bad options (naming the quantity).
LandscapeStudyResult run_landscape_study(const LandscapeStudyOptions& options);

}  // namespace whip::studies
