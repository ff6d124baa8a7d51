// The sweep runner (docs/sweeps.md): every point of a sweep spec
// (apps/studies/sweep_spec.hpp) evaluated, or optimised, on an engine that
// hands the points out dynamically (threads on one machine, or MPI ranks:
// apps/mpi/), each worker appending complete, flushed records (one JSON object
// per line, with the point's index) to its own file in DIR/records/. A resumed
// run skips every index with a complete record; a torn last line is redone.
// The merge writes DIR/table.csv and DIR/table.json in point order, and
// DIR/summary.json.
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "apps/studies/point_runner.hpp"
#include "apps/studies/sweep_spec.hpp"

namespace whip::studies {

// One point: its record (index, values, L_star, t_star, L_star_continuous, ok,
// message when it failed; optimize points also params, evaluations,
// failed_evaluations; wall_s).
nlohmann::json run_sweep_point(const SweepSpec& spec, const SweepPlan& plan, long index);
// The point's task: the spec's base task with the point's model and gain
// parameters applied (stiffness_scale with the spec's damping rule).
TaskSetupOptions sweep_point_task(const SweepSpec& spec, const SweepPlan& plan, const Eigen::VectorXd& values);
// An evaluate point's movement: the spec's base with the point's movement
// parameters, plus the motor noise (noise on every angle, noise_duration on
// every duration) from the stream (seed, point index) alone.
Eigen::VectorXd sweep_point_movement(const SweepSpec& spec, const SweepPlan& plan, const WhipTask& task,
                                     const Eigen::VectorXd& values, long index);

struct SweepRunOptions {
  std::string out_dir;
  bool resume = false;  // skip the points with a complete record (otherwise DIR must hold none)
  int threads = 1;      // per rank; 0: all hardware threads
  // > 0: run at most this many of the points without a record (the first in point order:
  // a trial, or one time-boxed chunk of a long sweep that --resume continues); the table
  // is merged only once every point has a record.
  long limit = 0;
  // On rank 0: (points handed out so far in this run, points to run in this run).
  std::function<void(long done, long total)> progress;
};

struct SweepSummary {
  long points = 0, ok = 0, failed = 0;
  long skipped = 0;  // points with a record before this run (resume)
  long remaining = 0;  // points still without a record (a --limit run); no table is merged then
  double L_min = 0.0, L_mean = 0.0, L_max = 0.0;
  long argmin = -1;
  Eigen::VectorXd argmin_values;
  double point_seconds = 0.0;  // the sum of the points' wall times
  nlohmann::json to_json(const std::vector<SweepParameter>& parameters) const;
};

// Runs the sweep; on rank 0 then merges it (the others return an empty summary).
SweepSummary run_sweep(const SweepSpec& spec, const SweepRunOptions& options, SweepEngine& engine);
// The merge of DIR alone (its spec.json and records/): throws InputError when
// a point has no record.
SweepSummary merge_sweep(const std::string& out_dir);
// The summary of DIR's records so far, writing nothing (an unfinished sweep).
SweepSummary sweep_records_summary(const std::string& out_dir);

}  // namespace whip::studies
