// `whip compare-optimizers`: thesis appendix C. ESCH, DIRECT-L, AGS and ISRES
// (or any --algorithms), --evals evaluations each, on the short, medium and
// long whips (or any --whips); the stochastic algorithms over --seeds seeds,
// reported as mean ± sd. The independent runs go to a thread pool; each run's
// result depends only on its (whip, algorithm, seed).
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "apps/commands.hpp"
#include "apps/progress.hpp"
#include "apps/task_options.hpp"
#include "core/error.hpp"
#include "core/output_file.hpp"
#include "core/provenance.hpp"
#include "optimize/compare.hpp"
#include "optimize/parallel.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::cli {
namespace {

struct CompareCliOptions {
  TaskCliOptions task;
  std::vector<std::string> whips = {"short", "medium", "long"};
  std::vector<std::string> algorithms = {"esch", "direct-l", "ags", "isres"};
  int evals = 600;
  int seeds = 5;
  unsigned first_seed = 0;
  int threads = 0;
  std::string out_dir;
  bool json = false;
  bool quiet = false;
};

// Table C.1 (embedded from data/thesis/table_c_1.json): thesis[whip][algorithm].
std::map<std::string, std::map<std::string, double>> thesis_table_c1() {
  const nlohmann::json j = nlohmann::json::parse(thesis_data("table_c_1"));
  std::map<std::string, std::map<std::string, double>> t;
  const auto algs = j.at("algorithms").get<std::vector<std::string>>();
  for (const auto& [whip, values] : j.at("whips").items())
    for (std::size_t i = 0; i < algs.size(); ++i) t[whip][algs[i]] = values.at(i).get<double>();
  return t;
}

std::string cell(const ValueSummary& s, bool stochastic) {
  if (s.n == 0) return "-";
  if (!stochastic || s.n == 1) return fmt::format("{:.4f}", s.mean);
  return fmt::format("{:.4f} ± {:.4f}", s.mean, s.sd);
}

void run_compare(CompareCliOptions o) {
  if (o.task.model.preset || o.task.model.model_file)
    throw InputError("--whip/--model with compare-optimizers: expected --whips LIST (presets, default short,medium,long)");
  if (o.whips.empty()) throw InputError("--whips is empty: expected a list of presets, e.g. short,medium,long");
  if (o.algorithms.empty()) throw InputError("--algorithms is empty: expected e.g. esch,direct-l,ags,isres");
  if (o.seeds < 1) throw InputError(fmt::format("--seeds {}: expected >= 1", o.seeds));
  if (o.evals < 1) throw InputError(fmt::format("--evals {}: expected >= 1", o.evals));
  if (o.threads < 0) throw InputError(fmt::format("--threads {}: expected >= 1 (or 0 for all cores)", o.threads));
  for (const auto& a : o.algorithms) {
    OptimizerOptions oo;
    oo.algorithm = a;
    oo.validate();
  }
  const int threads = o.threads == 0 ? hardware_threads() : o.threads;

  // One task per whip; the jobs refer to them.
  std::vector<ResolvedTask> tasks;
  for (const auto& w : o.whips) {
    TaskCliOptions to = o.task;
    to.model.preset = w;
    tasks.push_back(resolve_task(to));
  }
  std::vector<ComparisonJob> jobs;
  for (std::size_t w = 0; w < o.whips.size(); ++w) {
    const WhipTask* task = tasks[w].task.get();
    Eigen::VectorXd lower, upper;
    task_bounds(task->kind(), lower, upper);
    for (const auto& a : o.algorithms) {
      const int n_seeds = algorithm_is_stochastic(a) ? o.seeds : 1;
      for (int s = 0; s < n_seeds; ++s) {
        ComparisonJob j;
        j.problem = o.whips[w];
        j.algorithm = a;
        j.seed = o.first_seed + static_cast<unsigned>(s);
        j.objective = [task](const Eigen::VectorXd& x, bool& ok) {
          const TaskEvaluation e = task->evaluate(x);
          ok = e.ok;
          return e.L_star;
        };
        j.lower = lower;
        j.upper = upper;
        j.cost = static_cast<double>(task->model().nv);
        jobs.push_back(std::move(j));
      }
    }
  }

  const long total = static_cast<long>(jobs.size()) * o.evals;
  ProgressLine progress("compare-optimizers: evaluation", total, !o.quiet, 1000);
  long done = 0;
  std::vector<int> per_job(jobs.size(), 0);
  int runs_done = 0;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<ComparisonRun> runs =
      run_comparison(jobs, o.evals, threads, [&](int job, const EvaluationRecord&) {
        if (++per_job[static_cast<std::size_t>(job)] == o.evals) ++runs_done;
        progress.update(++done, fmt::format("({}/{} runs done)", runs_done, jobs.size()));
      });
  progress.finish();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Summaries: table[whip][algorithm] over the seeds.
  const auto thesis = thesis_table_c1();
  std::map<std::string, std::map<std::string, ValueSummary>> table;
  for (const auto& w : o.whips)
    for (const auto& a : o.algorithms) {
      std::vector<double> best;
      for (const auto& r : runs)
        if (r.problem == w && r.algorithm == a) best.push_back(r.result.best_value);
      table[w][a] = summarize(best);
    }

  long evaluations = 0;
  for (const auto& r : runs) evaluations += r.result.evaluations;
  if (!o.out_dir.empty()) {
    const std::filesystem::path dir = o.out_dir;
    create_output_folder(dir);
    OutputFile conv(dir / "convergence.csv"), rs(dir / "runs.csv"), md(dir / "table.md");
    const std::string provenance = csv_provenance_line(make_provenance(command_line()));
    conv << provenance;
    rs << provenance;
    conv << "whip,algorithm,seed,evaluation,L,best\n";
    for (const auto& r : runs) {
      const std::vector<double> best = best_so_far(r.values);
      for (std::size_t k = 0; k < r.values.size(); ++k)
        conv << fmt::format("{},{},{},{},{:.10g},{:.10g}\n", r.problem, r.algorithm, r.stochastic ? r.seed : 0, k + 1,
                            r.values[k], best[k]);
    }
    const auto names = task_parameter_names(tasks.front().task->kind());
    rs << fmt::format("whip,algorithm,seed,L_star,{},evaluations,failed,wall_s\n", fmt::join(names, ","));
    for (const auto& r : runs) {
      std::vector<std::string> p;
      for (Eigen::Index i = 0; i < r.result.best_params.size(); ++i) p.push_back(fmt::format("{:.6f}", r.result.best_params[i]));
      rs << fmt::format("{},{},{},{:.10g},{},{},{},{:.3f}\n", r.problem, r.algorithm, r.stochastic ? r.seed : 0,
                        r.result.best_value, fmt::join(p, ","), r.result.evaluations, r.failed, r.result.wall_s);
    }
    md << fmt::format("Minimum L* [m] within {} evaluations (stochastic: mean ± sd over {} seeds, {}..{}); thesis "
                      "table C.1 in brackets (one run each).\n\n",
                      o.evals, o.seeds, o.first_seed, o.first_seed + static_cast<unsigned>(o.seeds) - 1);
    md << "| whip | " << fmt::format("{}", fmt::join(o.algorithms, " | ")) << " |\n|---|";
    for (std::size_t i = 0; i < o.algorithms.size(); ++i) md << "---|";
    md << "\n";
    for (const auto& w : o.whips) {
      md << "| " << w << " |";
      for (const auto& a : o.algorithms) {
        md << " " << cell(table[w][a], algorithm_is_stochastic(a));
        if (thesis.count(w) && thesis.at(w).count(a)) md << fmt::format(" ({:.4f})", thesis.at(w).at(a));
        md << " |";
      }
      md << "\n";
    }
    conv.commit();
    rs.commit();
    md.commit();
  }

  if (o.json) {
    nlohmann::json t = nlohmann::json::object();
    for (const auto& w : o.whips)
      for (const auto& a : o.algorithms) {
        const ValueSummary& s = table[w][a];
        nlohmann::json c = {{"n", s.n}, {"mean", s.mean}, {"sd", s.sd}, {"min", s.min}, {"max", s.max}};
        c["thesis"] = thesis.count(w) && thesis.at(w).count(a) ? nlohmann::json(thesis.at(w).at(a)) : nlohmann::json(nullptr);
        t[w][a] = c;
      }
    nlohmann::json jr = nlohmann::json::array();
    for (const auto& r : runs)
      jr.push_back({{"whip", r.problem},
                    {"algorithm", r.algorithm},
                    {"seed", r.stochastic ? nlohmann::json(r.seed) : nlohmann::json(nullptr)},
                    {"L_star", r.result.best_value},
                    {"params", std::vector<double>(r.result.best_params.data(),
                                                   r.result.best_params.data() + r.result.best_params.size())},
                    {"evaluations", r.result.evaluations},
                    {"failed", r.failed},
                    {"wall_s", r.result.wall_s},
                    {"stop_reason", r.result.stop_reason}});
    const nlohmann::json j = {{"evaluations", o.evals},
                              {"seeds", o.seeds},
                              {"first_seed", o.first_seed},
                              {"whips", o.whips},
                              {"algorithms", o.algorithms},
                              {"table", t},
                              {"runs", jr},
                              {"threads", threads},
                              {"wall_s", wall},
                              {"total_evaluations", evaluations},
                              {"out", o.out_dir.empty() ? nlohmann::json(nullptr) : nlohmann::json(o.out_dir)}};
    fmt::print("{}\n", j.dump());
    return;
  }

  fmt::print("minimum L* [m] within {} evaluations; stochastic algorithms: mean ± sd over {} seeds ({}..{})\n", o.evals,
             o.seeds, o.first_seed, o.first_seed + static_cast<unsigned>(o.seeds) - 1);
  constexpr int width = 20;
  fmt::print("{:<10}", "");
  for (const auto& a : o.algorithms) fmt::print("{:>{}}", a, width);
  fmt::print("\n");
  for (const auto& w : o.whips) {
    fmt::print("{:<10}", w);
    for (const auto& a : o.algorithms) {
      const std::string c = cell(table[w][a], algorithm_is_stochastic(a));
      // "±" is one column wide but two bytes in UTF-8.
      const int pad = width + (c.find("±") != std::string::npos ? 1 : 0);
      fmt::print("{:>{}}", c, pad);
    }
    fmt::print("\n");
    if (thesis.count(w)) {
      fmt::print("{:<10}", "  thesis");
      for (const auto& a : o.algorithms)
        fmt::print("{:>{}}", thesis.at(w).count(a) ? fmt::format("{:.4f}", thesis.at(w).at(a)) : "-", width);
      fmt::print("\n");
    }
  }
  fmt::print("{} runs, {} evaluations in {:.1f} s wall on {} threads ({:.4f} s per evaluation per thread)\n", runs.size(),
             evaluations, wall, threads, wall * threads / static_cast<double>(std::max(1L, evaluations)));
  if (!o.out_dir.empty())
    fmt::print("written: {0}/convergence.csv, {0}/runs.csv, {0}/table.md\n", o.out_dir);
}

}  // namespace

void register_compare_optimizers(CLI::App& app) {
  auto o = std::make_shared<CompareCliOptions>();
  CLI::App* sub = app.add_subcommand("compare-optimizers",
                                     "Compare NLopt algorithms on the planar task (thesis appendix C, table C.1)");
  add_task_options(*sub, o->task);
  sub->add_option("--whips", o->whips, "Whip presets (default short,medium,long)")->delimiter(',')->type_name("LIST");
  sub->add_option("--algorithms", o->algorithms, "Algorithms (default esch,direct-l,ags,isres)")
      ->delimiter(',')
      ->type_name("LIST");
  sub->add_option("--evals", o->evals, "Evaluations per run (default 600)");
  sub->add_option("--seeds", o->seeds, "Seeds per stochastic algorithm (default 5)");
  sub->add_option("--first-seed", o->first_seed, "First seed; the runs use first .. first + seeds - 1 (default 0)");
  sub->add_option("--threads", o->threads, "Worker threads, one run each (default 0: all cores)");
  sub->add_option("--out", o->out_dir, "Directory for convergence.csv, runs.csv and table.md")->type_name("DIR");
  sub->add_flag("--quiet", o->quiet, "No progress line");
  sub->add_flag("--json", o->json, "Print one JSON object {table, runs, wall_s, ...}");
  sub->callback([o] { run_compare(*o); });
}

}  // namespace whip::cli
