#include "apps/studies/optimizer_comparison.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <mutex>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "apps/studies/point_runner.hpp"
#include "core/error.hpp"
#include "core/io/output_file.hpp"
#include "core/io/provenance.hpp"
#include "core/io/parallel.hpp"
#include "optimize/task_objective.hpp"
#include "optimize/thesis_data.hpp"

namespace whip::studies {
namespace {

void check_options(const ComparisonStudyOptions& o) {
  if (o.whips.empty()) throw InputError("the whip list is empty: expected a list of presets, e.g. short,medium,long");
  if (o.algorithms.empty()) throw InputError("the algorithm list is empty: expected e.g. esch,direct-l,ags,isres");
  if (o.seeds < 1) throw InputError(fmt::format("seeds {}: expected >= 1", o.seeds));
  if (o.evaluations < 1) throw InputError(fmt::format("evaluations {}: expected >= 1", o.evaluations));
  if (o.threads < 0) throw InputError(fmt::format("threads {}: expected >= 1 (or 0 for all cores)", o.threads));
  for (const auto& a : o.algorithms) {
    OptimizerOptions oo;
    oo.algorithm = a;
    oo.validate();
  }
}

std::vector<ComparisonJob> make_jobs(const ComparisonStudyOptions& o, const std::vector<TaskSetup>& tasks) {
  std::vector<ComparisonJob> jobs;
  for (std::size_t w = 0; w < o.whips.size(); ++w) {
    const WhipTask& task = *tasks[w].task;
    const Eigen::VectorXd& lower = task.space().lower;
    const Eigen::VectorXd& upper = task.space().upper;
    for (const auto& a : o.algorithms) {
      const int n_seeds = algorithm_is_stochastic(a) ? o.seeds : 1;
      for (int s = 0; s < n_seeds; ++s) {
        ComparisonJob j;
        j.problem = o.whips[w];
        j.algorithm = a;
        j.seed = o.first_seed + static_cast<unsigned>(s);
        j.objective = task_objective(task);
        j.lower = lower;
        j.upper = upper;
        j.cost = static_cast<double>(task.model().nv);
        jobs.push_back(std::move(j));
      }
    }
  }
  return jobs;
}

}  // namespace

std::vector<ComparisonRun> run_comparison(const std::vector<ComparisonJob>& jobs, int max_evaluations, int threads,
                                          const std::function<void(int, const EvaluationRecord&)>& on_evaluation) {
  check_comparison_jobs(jobs, max_evaluations);
  PointRunOptions run;  // the costliest jobs first (a shorter makespan); the results stay in job order
  for (std::size_t i = 0; i < jobs.size(); ++i) run.todo.push_back(static_cast<long>(i));
  std::stable_sort(run.todo.begin(), run.todo.end(), [&](long a, long b) {
    return jobs[static_cast<std::size_t>(a)].cost > jobs[static_cast<std::size_t>(b)].cost;
  });
  run.threads = threads <= 0 ? hardware_threads() : threads;
  run.poll_interrupts = false;  // a whole optimisation per point: SIGINT exits at once, as before
  std::vector<ComparisonRun> runs(jobs.size());
  std::mutex callback_mutex;
  ThreadEngine engine;
  run_points(run, engine, [&](long index) {
    const auto i = static_cast<std::size_t>(index);
    runs[i] = run_comparison_job(jobs[i], max_evaluations, [&](const EvaluationRecord& rec) {
      if (!on_evaluation) return;
      const std::lock_guard<std::mutex> lock(callback_mutex);
      on_evaluation(static_cast<int>(index), rec);
    });
    return nlohmann::json{{"index", index}, {"best", runs[i].result.best_value}};  // the run itself is in runs[i]
  });
  return runs;
}

std::string comparison_cell(const ValueSummary& s, bool stochastic) {
  if (s.n == 0) return "-";
  if (!stochastic || s.n == 1) return fmt::format("{:.4f}", s.mean);
  return fmt::format("{:.4f} ± {:.4f}", s.mean, s.sd);
}

ThesisTableC1 thesis_table_c1() {
  const nlohmann::json j = nlohmann::json::parse(thesis_data("table_c_1"));
  ThesisTableC1 t;
  const auto algs = j.at("algorithms").get<std::vector<std::string>>();
  for (const auto& [whip, values] : j.at("whips").items())
    for (std::size_t i = 0; i < algs.size(); ++i) t[whip][algs[i]] = values.at(i).get<double>();
  return t;
}

ComparisonStudyResult run_comparison_study(const ComparisonStudyOptions& o) {
  check_options(o);
  ComparisonStudyResult r;
  std::vector<TaskSetup> tasks;  // one per whip; the jobs refer to them
  for (const auto& w : o.whips) {
    TaskSetupOptions to = o.task;
    to.model = o.model_for_whip ? o.model_for_whip(w) : preset_task_model(w, o.task.kind);
    tasks.push_back(make_task(to));
  }
  r.parameter_names = tasks.front().task->parameter_names();
  const std::vector<ComparisonJob> jobs = make_jobs(o, tasks);
  r.threads = worker_threads(o.threads, static_cast<long long>(jobs.size()));
  const long total = static_cast<long>(jobs.size()) * o.evaluations;
  long done = 0;
  std::vector<int> per_job(jobs.size(), 0);
  int runs_done = 0;
  const auto start = std::chrono::steady_clock::now();
  r.runs = run_comparison(jobs, o.evaluations, r.threads, [&](int job, const EvaluationRecord&) {
    if (++per_job[static_cast<std::size_t>(job)] == o.evaluations) ++runs_done;
    ++done;
    if (o.progress) o.progress(done, total, runs_done, static_cast<int>(jobs.size()));
  });
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.thesis = thesis_table_c1();
  for (const auto& w : o.whips)
    for (const auto& a : o.algorithms) {
      std::vector<double> best;
      for (const auto& run : r.runs)
        if (run.problem == w && run.algorithm == a) best.push_back(run.result.best_value);
      r.table[w][a] = summarize(best);
    }
  for (const auto& run : r.runs) r.total_evaluations += run.result.evaluations;
  return r;
}

void write_comparison_files(const std::string& out_dir, const ComparisonStudyOptions& o,
                            const ComparisonStudyResult& r) {
  const std::filesystem::path dir = out_dir;
  create_output_folder(dir);
  OutputFile conv(dir / "convergence.csv"), rs(dir / "runs.csv"), md(dir / "table.md");
  const std::string provenance = csv_provenance_line(make_provenance(command_line()));
  conv << provenance;
  rs << provenance;
  conv << "whip,algorithm,seed,evaluation,L,best\n";
  for (const auto& run : r.runs) {
    const std::vector<double> best = best_so_far(run.values);
    for (std::size_t k = 0; k < run.values.size(); ++k)
      conv << fmt::format("{},{},{},{},{:.10g},{:.10g}\n", run.problem, run.algorithm, run.stochastic ? run.seed : 0,
                          k + 1, run.values[k], best[k]);
  }
  rs << fmt::format("whip,algorithm,seed,L_star,{},evaluations,failed,wall_s\n", fmt::join(r.parameter_names, ","));
  for (const auto& run : r.runs) {
    std::vector<std::string> p;
    for (Eigen::Index i = 0; i < run.result.best_params.size(); ++i)
      p.push_back(fmt::format("{:.6f}", run.result.best_params[i]));
    rs << fmt::format("{},{},{},{:.10g},{},{},{},{:.3f}\n", run.problem, run.algorithm, run.stochastic ? run.seed : 0,
                      run.result.best_value, fmt::join(p, ","), run.result.evaluations, run.failed, run.result.wall_s);
  }
  md << fmt::format("Minimum L* [m] within {} evaluations (stochastic: mean ± sd over {} seeds, {}..{}); thesis "
                    "table C.1 in brackets (one run each).\n\n",
                    o.evaluations, o.seeds, o.first_seed, o.first_seed + static_cast<unsigned>(o.seeds) - 1);
  md << "| whip | " << fmt::format("{}", fmt::join(o.algorithms, " | ")) << " |\n|---|";
  for (std::size_t i = 0; i < o.algorithms.size(); ++i) md << "---|";
  md << "\n";
  for (const auto& w : o.whips) {
    md << "| " << w << " |";
    for (const auto& a : o.algorithms) {
      md << " " << comparison_cell(r.table.at(w).at(a), algorithm_is_stochastic(a));
      if (r.thesis.count(w) && r.thesis.at(w).count(a)) md << fmt::format(" ({:.4f})", r.thesis.at(w).at(a));
      md << " |";
    }
    md << "\n";
  }
  conv.commit();
  rs.commit();
  md.commit();
}

}  // namespace whip::studies
