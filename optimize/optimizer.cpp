#include "optimize/optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <limits>
#include <map>

#include <fmt/format.h>
#include <nlopt.hpp>

#include "core/error.hpp"
#include "optimize/batch_search.hpp"

namespace whip {
namespace {

const std::map<std::string, nlopt::algorithm>& algorithm_table() {
  static const std::map<std::string, nlopt::algorithm> table = {
      {"direct-l", nlopt::GN_DIRECT_L},       {"direct", nlopt::GN_DIRECT},
      {"direct-l-rand", nlopt::GN_DIRECT_L_RAND}, {"esch", nlopt::GN_ESCH},
      {"ags", nlopt::GN_AGS},                 {"isres", nlopt::GN_ISRES},
      {"crs2", nlopt::GN_CRS2_LM},            {"nelder-mead", nlopt::LN_NELDERMEAD},
      {"sbplx", nlopt::LN_SBPLX},             {"bobyqa", nlopt::LN_BOBYQA}};
  return table;
}

using Clock = std::chrono::steady_clock;

struct Context {
  const Objective* objective = nullptr;
  const EvaluationCallback* on_evaluation = nullptr;
  int count = 0;
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x;
  std::exception_ptr error;  // thrown by the objective or the callback: rethrown after NLopt stops
};

double evaluate(Context& ctx, const Eigen::VectorXd& p) {
  const auto start = Clock::now();
  bool ok = true;
  const double value = (*ctx.objective)(p, ok);
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  ++ctx.count;
  if (value < ctx.best) {
    ctx.best = value;
    ctx.best_x = p;
  }
  if (*ctx.on_evaluation) (*ctx.on_evaluation)(EvaluationRecord{ctx.count, p, value, wall, ok});
  return value;
}

double trampoline(unsigned n, const double* x, double* grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  auto& ctx = *static_cast<Context*>(data);
  try {
    return evaluate(ctx, Eigen::Map<const Eigen::VectorXd>(x, n));
  } catch (...) {  // NLopt would keep only "nlopt failure": keep the error itself, and stop
    ctx.error = std::current_exception();
    throw nlopt::forced_stop();
  }
}

}  // namespace

std::vector<std::string> optimizer_algorithms() {
  std::vector<std::string> names;
  for (const auto& [name, _] : algorithm_table()) names.push_back(name);
  for (const std::string& name : batch_algorithms()) names.push_back(name);
  std::sort(names.begin(), names.end());
  return names;
}

bool algorithm_is_stochastic(const std::string& name) {
  return name == "esch" || name == "isres" || name == "crs2" || name == "direct-l-rand" || is_batch_algorithm(name);
}

void OptimizerOptions::validate() const {
  if (!algorithm_table().count(algorithm) && !is_batch_algorithm(algorithm))
    throw InputError(fmt::format("algorithm '{}' is unknown: expected one of {}", algorithm,
                                 fmt::join(optimizer_algorithms(), ", ")));
  if (max_evaluations < 1) throw InputError(fmt::format("evaluations = {}: expected >= 1", max_evaluations));
  if (population != 0 && !is_batch_algorithm(algorithm))
    throw InputError(fmt::format("population {} with algorithm '{}': expected one of {} (the others have none)",
                                 population, algorithm, fmt::join(batch_algorithms(), ", ")));
  if (population < 0 || population == 1)
    throw InputError(fmt::format("population {}: expected >= 2 (or 0: the algorithm's default)", population));
}

OptimizerResult minimize(const Objective& objective, const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                         Eigen::VectorXd x0, const OptimizerOptions& options, const EvaluationCallback& on_evaluation) {
  options.validate();
  if (is_batch_algorithm(options.algorithm))
    return minimize_batch(parallel_batch(objective, 1), lower, upper, std::move(x0), options, on_evaluation);
  const auto n = static_cast<unsigned>(lower.size());
  if (x0.size() == 0) x0 = 0.5 * (lower + upper);
  nlopt::opt opt(algorithm_table().at(options.algorithm), n);
  opt.set_lower_bounds(std::vector<double>(lower.data(), lower.data() + n));
  opt.set_upper_bounds(std::vector<double>(upper.data(), upper.data() + n));
  opt.set_maxeval(options.max_evaluations);
  nlopt::srand(options.seed);
  Context ctx;
  ctx.objective = &objective;
  ctx.on_evaluation = &on_evaluation;
  opt.set_min_objective(trampoline, &ctx);
  std::vector<double> x(x0.data(), x0.data() + n);
  double value = 0.0;
  OptimizerResult result;
  const auto start = Clock::now();
  try {
    const nlopt::result r = opt.optimize(x, value);
    result.stop_reason = r == nlopt::MAXEVAL_REACHED ? "evaluation budget reached" : fmt::format("nlopt code {}", static_cast<int>(r));
  } catch (const nlopt::roundoff_limited&) {
    result.stop_reason = "round-off limited";
  } catch (const nlopt::forced_stop&) {
    if (ctx.error) std::rethrow_exception(ctx.error);
    result.stop_reason = "forced stop";
  } catch (const std::exception& e) {
    if (ctx.error) std::rethrow_exception(ctx.error);
    if (ctx.count == 0) throw InputError(fmt::format("NLopt {} failed: {}", options.algorithm, e.what()));
    result.stop_reason = fmt::format("stopped: {}", e.what());
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.best_value = ctx.best;
  result.best_params = ctx.best_x;
  result.evaluations = ctx.count;
  result.algorithm = options.algorithm;
  return result;
}

void PolishOptions::validate() const {
  if (algorithm.empty()) return;
  if (algorithm != "bobyqa" && algorithm != "sbplx" && algorithm != "nelder-mead")
    throw InputError(fmt::format("polish algorithm '{}' is unknown: expected bobyqa, sbplx or nelder-mead", algorithm));
  if (starts < 1) throw InputError(fmt::format("polish starts = {}: expected >= 1", starts));
  if (evaluations < starts)
    throw InputError(fmt::format("polish evaluations = {}: expected >= the number of starts ({})", evaluations, starts));
  if (!(min_separation >= 0.0)) throw InputError(fmt::format("min separation = {}: expected >= 0", min_separation));
}

int PolishedResult::local_evaluations() const {
  int n = 0;
  for (const OptimizerResult& r : local) n += r.evaluations;
  return n;
}
int PolishedResult::evaluations() const { return global.evaluations + local_evaluations(); }
double PolishedResult::wall_s() const {
  double w = global.wall_s;
  for (const OptimizerResult& r : local) w += r.wall_s;
  return w;
}

std::vector<Eigen::VectorXd> best_distinct_points(std::vector<EvaluationRecord> records, const Eigen::VectorXd& lower,
                                                  const Eigen::VectorXd& upper, int count, double min_separation) {
  std::stable_sort(records.begin(), records.end(),
                   [](const EvaluationRecord& a, const EvaluationRecord& b) { return a.value < b.value; });
  const Eigen::ArrayXd width = (upper - lower).array().max(1e-300);
  std::vector<Eigen::VectorXd> picked;
  for (const EvaluationRecord& r : records) {
    if (static_cast<int>(picked.size()) >= count) break;
    if (!r.ok) continue;
    bool distinct = true;
    for (const Eigen::VectorXd& p : picked)
      if (((r.params - p).array().abs() / width).maxCoeff() <= min_separation) distinct = false;
    if (distinct) picked.push_back(r.params);
  }
  return picked;
}

PolishedResult minimize_and_polish(const Objective& objective, const Eigen::VectorXd& lower,
                                   const Eigen::VectorXd& upper, Eigen::VectorXd x0, const OptimizerOptions& options,
                                   const PolishOptions& polish, const EvaluationCallback& on_evaluation,
                                   const BatchObjective& batch) {
  polish.validate();
  PolishedResult out;
  std::vector<EvaluationRecord> global_records;
  int offset = 0;
  std::string phase = "global";
  const EvaluationCallback forward = [&](const EvaluationRecord& rec) {
    EvaluationRecord r = rec;
    r.index += offset;
    r.phase = phase;
    if (phase == "global") global_records.push_back(r);
    if (on_evaluation) on_evaluation(r);
  };
  out.global = batch && is_batch_algorithm(options.algorithm)
                   ? minimize_batch(batch, lower, upper, std::move(x0), options, forward)
                   : minimize(objective, lower, upper, std::move(x0), options, forward);
  out.best_value = out.global.best_value;
  out.best_params = out.global.best_params;
  if (polish.algorithm.empty()) return out;
  out.starts = best_distinct_points(global_records, lower, upper, polish.starts, polish.min_separation);
  const int n_starts = static_cast<int>(out.starts.size());
  for (int k = 0; k < n_starts; ++k) {
    OptimizerOptions local;
    local.algorithm = polish.algorithm;
    local.max_evaluations = polish.evaluations / n_starts + (k < polish.evaluations % n_starts ? 1 : 0);
    offset = out.global.evaluations + out.local_evaluations();
    phase = fmt::format("polish-{}", k + 1);
    out.local.push_back(minimize(objective, lower, upper, out.starts[static_cast<std::size_t>(k)], local, forward));
    if (out.local.back().best_value < out.best_value) {
      out.best_value = out.local.back().best_value;
      out.best_params = out.local.back().best_params;
      out.best_phase = phase;
    }
  }
  return out;
}

}  // namespace whip
