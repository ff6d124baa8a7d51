// `whip crosscheck`: options (apps/cli/cmd_crosscheck.cpp) and the runs, which
// exist only in builds with MuJoCo (apps/cli/crosscheck_report.cpp, apps/cli/crosscheck_suite.cpp).
#pragma once
#include <cstdint>
#include <string>

#include "apps/cli/task_options.hpp"

namespace whip::cli {

struct CrosscheckOptions {
  TaskCliOptions task;  // model, task and integrator options
  bool task_given = false, duration_given = false;
  std::string params;   // default: the thesis's optimum for the preset
  int states = 100;
  std::uint64_t seed = 2022;
  double max_cond = 1e8;
  double angle = 0.3;   // model mode: the release angle of the first joint
  int repeats = 31;           // timing rounds
  long timing_steps = 1000;   // steps per round
  bool timing = true;
  double tolerance = 1e-9;      // relative error bound on qacc and M (the verdict of --task and model mode)
  double tip_tolerance = 1e-6;  // tip difference bound at 1 s [m]
  bool suite = false;
  bool json = false;
  bool quiet = false;
};

void run_crosscheck(const CrosscheckOptions& options);  // one model or one task
void run_crosscheck_suite(const CrosscheckOptions& options);  // every acceptance case

}  // namespace whip::cli
