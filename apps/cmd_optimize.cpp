// `whip optimize`: find the movement that brings the whip tip to the target
// (thesis §7.3), with NLopt, optionally polished by a local method from the best
// distinct global points (--polish). Every evaluation is appended to
// DIR/evaluations.csv with its phase and flushed as it completes; a live progress line goes to stderr.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/list_parse.hpp"
#include "apps/task_options.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/provenance.hpp"
#include "optimize/optimizer.hpp"
#include "optimize/task_settings.hpp"

namespace whip::cli {
namespace {

struct OptimizeCliOptions {
  TaskCliOptions task;
  OptimizerOptions optimizer;
  PolishOptions polish;
  std::string x0;  // start point (default: the midpoint of the bounds)
  std::string out_dir;
  bool json = false;
  bool quiet = false;
};

class ProgressLine {
 public:
  ProgressLine(int total, bool enabled) : total_(total), enabled_(enabled), tty_(isatty(fileno(stderr)) != 0) {}
  void update(int k, double best) {
    if (!enabled_) return;
    const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
    const double rate = wall > 0 ? k / wall : 0.0;
    const double eta = rate > 0 ? (total_ - k) / rate : 0.0;
    const std::string line =
        fmt::format("evaluation {}/{}  best L {:.5f} m  {:.1f} eval/s  ETA {:.0f} s", k, total_, best, rate, eta);
    if (tty_) {
      fmt::print(stderr, "\r{}   ", line);
      if (k == total_) fmt::print(stderr, "\n");
    } else if (k % 50 == 0 || k == total_) {
      fmt::print(stderr, "{}\n", line);
    }
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && tty_) fmt::print(stderr, "\n");
  }

 private:
  using Clock = std::chrono::steady_clock;
  int total_;
  bool enabled_, tty_;
  Clock::time_point start_ = Clock::now();
};

void run_optimize(const OptimizeCliOptions& o) {
  o.optimizer.validate();
  const ResolvedTask r = resolve_task(o.task);
  const WhipTask& task = *r.task;
  const TaskKind kind = task.kind();
  const std::vector<std::string> names = task.parameter_names();
  if (!o.polish.algorithm.empty() && o.polish.evaluations == 0)
    throw InputError("--polish: expected --polish-evals N as well (the local evaluation budget)");
  o.polish.validate();
  Eigen::VectorXd lower, upper;
  lower = task.space().lower;
  upper = task.space().upper;
  // The upper corner is the longest movement the bounds allow (every family's end grows with its durations).
  const double longest = task.space().end_time(upper, task.options().activation_time);
  if (task.space().family != MovementFamily::single && longest > task.options().duration)
    throw InputError(fmt::format("--duration {} s: the {} movement's bounds allow movements that end at {} s: expected "
                                 "--duration >= {}",
                                 task.options().duration, to_string(task.space().family), longest, longest));
  Eigen::VectorXd x0;
  if (!o.x0.empty()) {
    x0 = parse_vector(o.x0, "--x0", task.parameter_count(), fmt::format("{}", fmt::join(names, ",")));
    for (Eigen::Index i = 0; i < x0.size(); ++i)
      if (x0[i] < lower[i] || x0[i] > upper[i])
        throw InputError(fmt::format("--x0: {} = {} lies outside its bounds [{}, {}]", names[static_cast<std::size_t>(i)],
                                     x0[i], lower[i], upper[i]));
  }

  const Provenance provenance = make_provenance(optimization_settings_text(task, o.optimizer));
  std::optional<OutputFile> log;
  if (!o.out_dir.empty()) {
    create_output_folder(o.out_dir);
    log.emplace(std::filesystem::path(o.out_dir) / "evaluations.csv", OutputFile::Mode::log);
    log->record(csv_provenance_line(provenance) + fmt::format("index,{},L,wall_s,ok,phase\n", fmt::join(names, ",")));
  }

  int failed = 0;
  double best = failed_evaluation_penalty;
  const int budget = o.optimizer.max_evaluations + (o.polish.algorithm.empty() ? 0 : o.polish.evaluations);
  ProgressLine progress(budget, !o.quiet);
  const Objective objective = [&](const Eigen::VectorXd& x, bool& ok) {
    const TaskEvaluation e = task.evaluate(x);
    ok = e.ok;
    return e.L_star;  // a failed evaluation carries failed_evaluation_penalty
  };
  const EvaluationCallback on_evaluation = [&](const EvaluationRecord& rec) {
    if (!rec.ok) ++failed;
    best = std::min(best, rec.value);
    if (log) {
      std::string line = std::to_string(rec.index);
      for (Eigen::Index i = 0; i < rec.params.size(); ++i) line += fmt::format(",{:.17g}", rec.params[i]);
      log->record(line + fmt::format(",{:.17g},{:.6f},{},{}\n", rec.value, rec.wall_s, rec.ok ? 1 : 0, rec.phase));
    }
    progress.update(rec.index, best);
  };
  const PolishedResult pr = minimize_and_polish(objective, lower, upper, x0, o.optimizer, o.polish, on_evaluation);
  const OptimizerResult& res = pr.global;
  progress.finish();
  const TaskEvaluation best_eval = task.evaluate(pr.best_params);
  const int evaluations = pr.evaluations();
  const double wall = pr.wall_s();

  const std::vector<double> params(pr.best_params.data(), pr.best_params.data() + pr.best_params.size());
  const char* movement = to_string(task.space().family);
  if (log) {
    log->commit();
    const nlohmann::json best_json = {{"L_star", pr.best_value},
                                 {"L_star_continuous", best_eval.L_star_continuous},
                                 {"params", params},
                                 {"names", names},
                                 {"movement", movement},
                                 {"evaluations", evaluations},
                                 {"provenance", to_json(provenance)}};
    write_file(std::filesystem::path(o.out_dir) / "best.json", best_json.dump(2) + "\n");
  }
  nlohmann::json polish = nullptr;
  if (!o.polish.algorithm.empty()) {
    polish = {{"algorithm", o.polish.algorithm}, {"evaluations", pr.local_evaluations()}, {"starts", nlohmann::json::array()}};
    for (std::size_t k = 0; k < pr.local.size(); ++k) {
      const Eigen::VectorXd& s = pr.starts[k];
      polish["starts"].push_back({{"from", std::vector<double>(s.data(), s.data() + s.size())},
                                  {"L_star", pr.local[k].best_value},
                                  {"evaluations", pr.local[k].evaluations},
                                  {"stop_reason", pr.local[k].stop_reason}});
    }
  }
  if (o.json) {
    nlohmann::json j = {{"L_star", pr.best_value},
                        {"t_star", best_eval.t_star},
                        {"L_star_continuous", best_eval.L_star_continuous},
                        {"t_star_continuous", best_eval.t_star_continuous},
                        {"params", params},
                        {"names", names},
                        {"movement", movement},
                        {"evaluations", evaluations},
                        {"global_evaluations", res.evaluations},
                        {"polish_evaluations", pr.local_evaluations()},
                        {"best_phase", pr.best_phase},
                        {"global_L_star", res.best_value},
                        {"polish", polish},
                        {"failed_evaluations", failed},
                        {"wall_s", wall},
                        {"seconds_per_evaluation", wall / std::max(1, evaluations)},
                        {"algorithm", res.algorithm},
                        {"seed", o.optimizer.seed},
                        {"task", to_string(kind)},
                        {"stop_reason", res.stop_reason}};
    j["provenance"] = to_json(provenance);
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("task {} ({}), {} movement, {} with {} evaluations ({} failed), {:.2f} s wall ({:.4f} s per evaluation)\n",
             to_string(kind), r.model_description, movement, res.algorithm, res.evaluations, failed, res.wall_s,
             res.wall_s / std::max(1, res.evaluations));
  if (!o.polish.algorithm.empty()) {
    fmt::print("global L* = {:.6f} m; polish {} from {} start(s), {} evaluations:\n", res.best_value, o.polish.algorithm,
               pr.local.size(), pr.local_evaluations());
    for (std::size_t k = 0; k < pr.local.size(); ++k)
      fmt::print("  polish-{}: L* = {:.6f} m in {} evaluations ({})\n", k + 1, pr.local[k].best_value,
                 pr.local[k].evaluations, pr.local[k].stop_reason);
    fmt::print("split: {} global + {} local = {} evaluations; best from {}\n", res.evaluations, pr.local_evaluations(),
               evaluations, pr.best_phase);
  }
  fmt::print("L* = {:.6f} m at t* = {:.4f} s; between steps L*c = {:.6f} m at {:.5f} s\n", pr.best_value, best_eval.t_star,
             best_eval.L_star_continuous, best_eval.t_star_continuous);
  for (std::size_t i = 0; i < names.size(); ++i) fmt::print("  {:<7} = {:+.6f}\n", names[i], params[i]);
}

}  // namespace

void register_optimize(CLI::App& app) {
  auto o = std::make_shared<OptimizeCliOptions>();
  CLI::App* sub = app.add_subcommand("optimize", "Optimise the arm movement that brings the whip tip to the target");
  add_task_options(*sub, o->task);
  sub->add_option("--algorithm", o->optimizer.algorithm,
                  "direct-l (default, GN_DIRECT_L), direct, direct-l-rand, esch, ags, isres, crs2, nelder-mead, sbplx, "
                  "bobyqa");
  sub->add_option("--evals", o->optimizer.max_evaluations, "Evaluation budget (default 600)");
  sub->add_option("--seed", o->optimizer.seed, "Seed of the stochastic algorithms (default 0)");
  sub->add_option("--x0", o->x0, "Start point (default: the midpoint of the bounds)")->type_name("LIST");
  sub->add_option("--polish", o->polish.algorithm,
                  "After the global run, polish with a local method: bobyqa, sbplx or nelder-mead");
  sub->add_option("--polish-evals", o->polish.evaluations, "Local evaluation budget, split over the starts");
  sub->add_option("--polish-starts", o->polish.starts,
                  "Polish from the K best distinct global points (default 1; distinct: some coordinate differs by "
                  "more than 5% of its bound's width)");
  sub->add_option("--out", o->out_dir, "Directory for evaluations.csv and best.json")->type_name("DIR");
  sub->add_flag("--quiet", o->quiet, "No progress line");
  sub->add_flag("--json", o->json, "Print one JSON object {L_star, params, evaluations, wall_s, algorithm, ...}");
  sub->callback([o] { run_optimize(*o); });
}

}  // namespace whip::cli
