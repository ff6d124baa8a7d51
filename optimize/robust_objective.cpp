#include "optimize/robust_objective.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <fmt/format.h>

#include "core/checked_number.hpp"
#include "core/error.hpp"
#include "core/io/parallel.hpp"

namespace whip {
namespace {

constexpr std::uint64_t kRobustKey = 0x726f62757374ULL;  // "robust": the draws' streams (seed ^ key, k)
constexpr int kMaxDraws = 10000;

}  // namespace

const char* to_string(RobustStatistic s) { return s == RobustStatistic::mean ? "mean" : "worst"; }

RobustStatistic parse_robust_statistic(const std::string& text) {
  if (text == "mean") return RobustStatistic::mean;
  if (text == "worst") return RobustStatistic::worst;
  throw InputError(fmt::format("robust statistic '{}': expected mean or worst", text));
}

void RobustOptions::validate() const {
  if (draws < 1 || draws > kMaxDraws)
    throw InputError(fmt::format("robust draws {}: expected 1 to {}", draws, kMaxDraws));
  check_in_range(noise.angles, 0.0, 1.0, "robust angle noise");
  check_in_range(noise.durations, 0.0, 1.0, "robust duration noise");
  if (noise.angles == 0.0 && noise.durations == 0.0)
    throw InputError("robust angle noise 0 with the duration noise 0: expected at least one of them positive");
}

std::string robust_settings_text(const RobustOptions& o) {
  return fmt::format("robust {} of {} draws\nrobust noise {:.17g} rad {:.17g} s\nrobust seed {}\n",
                     to_string(o.statistic), o.draws, o.noise.angles, o.noise.durations, o.seed);
}

Eigen::VectorXd robust_draw(const WhipTask& task, const Eigen::VectorXd& x, const RobustOptions& o, int k) {
  Eigen::VectorXd y = x;
  KeyedRandom stream(o.seed ^ kRobustKey, static_cast<std::uint64_t>(k));
  add_motor_noise(y, task.parameter_names(), o.noise, stream);
  return y;
}

RobustEvaluation evaluate_robust(const WhipTask& task, const Eigen::VectorXd& x, const RobustOptions& o) {
  o.validate();
  RobustEvaluation r;
  r.statistic = o.statistic;
  r.values.assign(static_cast<std::size_t>(o.draws), failed_evaluation_penalty);
  std::vector<char> ok(static_cast<std::size_t>(o.draws), 0);
  parallel_for(o.draws, worker_threads(o.threads, o.draws), [&](int k) {
    TaskEvaluation e;
    try {
      e = task.evaluate(robust_draw(task, x, o, k));
    } catch (const InputError&) {  // the noise made it no movement (a duration <= 0): a failed draw
      e.ok = false;
    }
    r.values[static_cast<std::size_t>(k)] = e.ok ? e.objective : failed_evaluation_penalty;
    ok[static_cast<std::size_t>(k)] = e.ok ? 1 : 0;
  });
  r.failed = static_cast<int>(std::count(ok.begin(), ok.end(), 0));
  // In the order of k, whatever the threads: the sum is the same number every time.
  r.value = o.statistic == RobustStatistic::mean
                ? std::accumulate(r.values.begin(), r.values.end(), 0.0) / static_cast<double>(o.draws)
                : *std::max_element(r.values.begin(), r.values.end());
  return r;
}

Objective robust_objective(const WhipTask& task, const RobustOptions& options) {
  options.validate();
  const WhipTask* t = &task;
  return [t, options](const Eigen::VectorXd& x, bool& ok) {
    const RobustEvaluation r = evaluate_robust(*t, x, options);
    ok = r.failed == 0;
    return r.value;
  };
}

}  // namespace whip
