// `whip optimize`: find the movement that brings the whip tip to the target
// (thesis §7.3), with NLopt. Every evaluation is appended to
// DIR/evaluations.csv and flushed as it completes; a live progress line goes to stderr.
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
  const std::vector<std::string> names = task_parameter_names(kind);

  const Provenance provenance = make_provenance(optimization_settings_text(task, o.optimizer));
  std::optional<OutputFile> log;
  if (!o.out_dir.empty()) {
    create_output_folder(o.out_dir);
    log.emplace(std::filesystem::path(o.out_dir) / "evaluations.csv", OutputFile::Mode::log);
    log->record(csv_provenance_line(provenance) + fmt::format("index,{},L,wall_s,ok\n", fmt::join(names, ",")));
  }

  Eigen::VectorXd lower, upper;
  task_bounds(kind, lower, upper);
  int failed = 0;
  double best = failed_evaluation_penalty;
  ProgressLine progress(o.optimizer.max_evaluations, !o.quiet);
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
      log->record(line + fmt::format(",{:.17g},{:.6f},{}\n", rec.value, rec.wall_s, rec.ok ? 1 : 0));
    }
    progress.update(rec.index, best);
  };
  const OptimizerResult res = minimize(objective, lower, upper, {}, o.optimizer, on_evaluation);
  progress.finish();
  const TaskEvaluation best_eval = task.evaluate(res.best_params);

  const std::vector<double> params(res.best_params.data(), res.best_params.data() + res.best_params.size());
  if (log) {
    log->commit();
    const nlohmann::json best = {{"L_star", res.best_value}, {"params", params}, {"names", names},
                                 {"evaluations", res.evaluations}, {"provenance", to_json(provenance)}};
    write_file(std::filesystem::path(o.out_dir) / "best.json", best.dump(2) + "\n");
  }
  if (o.json) {
    nlohmann::json j = {{"L_star", res.best_value},
                        {"t_star", best_eval.t_star},
                        {"params", params},
                        {"names", names},
                        {"evaluations", res.evaluations},
                        {"failed_evaluations", failed},
                        {"wall_s", res.wall_s},
                        {"seconds_per_evaluation", res.wall_s / std::max(1, res.evaluations)},
                        {"algorithm", res.algorithm},
                        {"seed", o.optimizer.seed},
                        {"task", to_string(kind)},
                        {"stop_reason", res.stop_reason}};
    fmt::print("{}\n", j.dump());
    return;
  }
  fmt::print("task {} ({}), {} with {} evaluations ({} failed), {:.2f} s wall ({:.4f} s per evaluation)\n",
             to_string(kind), r.model_description, res.algorithm, res.evaluations, failed, res.wall_s,
             res.wall_s / std::max(1, res.evaluations));
  fmt::print("L* = {:.6f} m at t* = {:.4f} s\n", res.best_value, best_eval.t_star);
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
  sub->add_option("--out", o->out_dir, "Directory for evaluations.csv and best.json")->type_name("DIR");
  sub->add_flag("--quiet", o->quiet, "No progress line");
  sub->add_flag("--json", o->json, "Print one JSON object {L_star, params, evaluations, wall_s, algorithm, ...}");
  sub->callback([o] { run_optimize(*o); });
}

}  // namespace whip::cli
