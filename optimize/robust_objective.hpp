// A robust objective, as an option (issue 34, item 4): the mean or the worst
// objective value (L*, or any task objective) over a fixed set of motor-noise
// perturbations of the movement (optimize/motor_noise.hpp), evaluated on
// threads. The draws are common random numbers: draw k perturbs every
// candidate movement by the same normals (stream (seed, k)), so the robust
// objective is a deterministic function of the movement, which DIRECT-L, a
// resumed log and a thread count need. A draw that fails (it diverges, or
// the noise left a duration <= 0) counts with failed_evaluation_penalty, and
// the evaluation is then marked failed.
//
//   RobustOptions r;  r.statistic = RobustStatistic::mean;  r.draws = 16;
//   const Objective f = robust_objective(task, r);   // x -> mean L* over the draws
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "optimize/motor_noise.hpp"
#include "optimize/optimizer.hpp"
#include "optimize/whip_task.hpp"

namespace whip {

enum class RobustStatistic { mean, worst };
const char* to_string(RobustStatistic s);
RobustStatistic parse_robust_statistic(const std::string& text);  // "mean" | "worst"; InputError otherwise

struct RobustOptions {
  RobustStatistic statistic = RobustStatistic::mean;
  int draws = 16;                        // perturbed movements per evaluation
  MotorNoise noise{0.01, 0.01};          // the motor-noise study's sigma = 0.01 (rad, s)
  std::uint64_t seed = 0;                // the draws' streams
  int threads = 0;                       // <= 0: every hardware thread
  void validate() const;                 // throws InputError naming the value
};
// The lines of the settings text (resume checks them): statistic, draws, noise, seed; not the threads.
std::string robust_settings_text(const RobustOptions& options);

// Draw k of the set: x with the noise of stream (seed, k).
Eigen::VectorXd robust_draw(const WhipTask& task, const Eigen::VectorXd& x, const RobustOptions& options, int k);

// The objective value of each draw (failed ones: failed_evaluation_penalty) and their statistic.
struct RobustEvaluation {
  RobustStatistic statistic = RobustStatistic::mean;
  std::vector<double> values;
  int failed = 0;
  double value = failed_evaluation_penalty;  // the mean or the worst of `values`
};
RobustEvaluation evaluate_robust(const WhipTask& task, const Eigen::VectorXd& x, const RobustOptions& options);

// x -> (statistic, ok = no draw failed); refers to `task`, which must outlive it.
Objective robust_objective(const WhipTask& task, const RobustOptions& options);

}  // namespace whip
