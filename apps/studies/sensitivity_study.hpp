// The authors' sensitivity study (their repository's main_whip_sensitivity.py):
// from a hitting movement, each parameter in turn is moved by step, 2 step, ...
// in one direction, the others held, until the movement stops hitting (the hit
// criterion of optimize/hit.hpp); then the same in the other direction. Each
// search stops at the first miss or after max_steps steps (500 x 0.001 = 0.5 by
// default). The parameter's interval is [base - k_down step, base + k_up step],
// k the last hitting step either way. The 2 x (parameters) searches run on threads.
//
//   studies::SensitivityOptions o;                       // step 0.001, 500 steps, all parameters
//   const studies::SensitivityResult r = studies::run_sensitivity(task, params, o);
//   studies::write_sensitivity_csv("out/sensitivity.csv", task, r);
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimize/whip_task.hpp"

namespace whip::studies {

struct SensitivityOptions {
  double step = 0.001;          // the offset per step [rad or s]
  int max_steps = 500;          // per direction: the search is capped at +-max_steps * step
  std::vector<int> parameters;  // indices into the task's parameters; empty: every one
  int threads = 0;              // <= 0: all cores
  // The evaluations done so far (the base movement first): called under a lock, from the workers.
  std::function<void(int done)> progress;
};

// One direction's search: why it stopped, and where.
struct SensitivitySearch {
  int last_hit = 0;    // the last step k that hit (0: the base movement only)
  int first_miss = 0;  // the step that stopped it; 0 when capped or none ran
  // "miss" (it stopped hitting), "cap" (max_steps all hit), "failed" (the
  // evaluation diverged or its initial posture is singular: not a hit), "invalid"
  // (the parameter left its domain, e.g. D <= 0) or "base" (the base movement misses).
  std::string stop;
  double miss_distance = 0.0;  // the hit distance of the step that stopped it [m]
  int evaluations = 0;
};

struct SensitivityRow {
  std::string name;
  int index = 0;
  double base = 0.0;
  SensitivitySearch down, up;
};

struct SensitivityResult {
  TaskEvaluation base;  // the movement itself
  std::vector<SensitivityRow> rows;
  double step = 0.0;
  int max_steps = 0;
  int evaluations = 0;  // the base movement's included
  int threads = 1;
  double wall_s = 0.0;
  // The interval's edges: the last hitting offsets, and the first missing ones.
  double lower(const SensitivityRow& r) const { return r.base - r.down.last_hit * step; }
  double upper(const SensitivityRow& r) const { return r.base + r.up.last_hit * step; }
};

// Throws InputError when the task's objective is not the hit (the study counts
// hits), for a step that is not finite and > 0, max_steps < 1 or a parameter
// index out of range. Interrupts (core/io/interrupt.hpp) stop it between evaluations.
SensitivityResult run_sensitivity(const WhipTask& task, const Eigen::VectorXd& params, const SensitivityOptions& options);
// The same checks alone (before a command creates its output folder).
void check_sensitivity(const WhipTask& task, const Eigen::VectorXd& params, const SensitivityOptions& options);

// The table, one row per parameter, with the task's provenance line:
// parameter,base,lower,upper,lower_offset,upper_offset,lower_miss,upper_miss,
// lower_stop,upper_stop,lower_miss_distance,upper_miss_distance,evaluations
// (a *_miss is the first missing value, empty when the search did not miss).
void write_sensitivity_csv(const std::string& path, const WhipTask& task, const SensitivityResult& result);

}  // namespace whip::studies
