#include "apps/studies/sweep_study.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <optional>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "apps/studies/sweep_records.hpp"
#include "core/error.hpp"
#include "core/io/interrupt.hpp"
#include "core/io/output_file.hpp"
#include "core/io/provenance.hpp"
#include "optimize/result_json.hpp"
#include "optimize/motor_noise.hpp"
#include "core/io/parallel.hpp"

namespace whip::studies {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr std::uint64_t kNoiseKey = 0x6e6f697365ULL;  // the noise streams: (seed ^ key, point index)

std::vector<double> as_vector(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

}  // namespace

TaskSetupOptions sweep_point_task(const SweepSpec& s, const SweepPlan& plan, const Eigen::VectorXd& values) {
  TaskSetupOptions t = s.task;
  WhipSpec& w = t.model.whip;
  std::optional<double> taper;
  for (std::size_t j = 0; j < plan.parameters().size(); ++j) {
    const std::string& name = plan.parameters()[j].name;
    const double v = values[static_cast<Eigen::Index>(j)];
    if (name == "gains_scale") t.gains_scale = v;
    if (name == "stiffness_scale") {
      t.stiffness_scale = v;
      t.damping_scale = damping_scale(s.damping_rule, v);
    }
    if (name == "stiffness") w.stiffness.assign(w.stiffness.size(), v);
    if (name == "damping") w.damping.assign(w.damping.size(), v);
    if (name == "mass") w.mass.assign(w.mass.size(), v);
    if (name == "taper") taper = v;
  }
  if (taper) w = tapered_whip(w, *taper, s.taper_stiffness);  // m_N / m_1 = taper at the same total mass
  w.validate();
  return t;
}

Eigen::VectorXd sweep_point_movement(const SweepSpec& s, const SweepPlan& plan, const WhipTask& task,
                               const Eigen::VectorXd& values, long index) {
  Eigen::VectorXd x = s.base;
  const std::vector<std::string>& names = task.parameter_names();
  double noise = 0.0, noise_duration = 0.0;
  for (std::size_t j = 0; j < plan.parameters().size(); ++j) {
    const std::string& name = plan.parameters()[j].name;
    const auto it = std::find(names.begin(), names.end(), name);
    if (it != names.end()) x[it - names.begin()] = values[static_cast<Eigen::Index>(j)];
    if (name == "noise") noise = values[static_cast<Eigen::Index>(j)];
    if (name == "noise_duration") noise_duration = values[static_cast<Eigen::Index>(j)];
  }
  if (noise > 0.0 || noise_duration > 0.0) {
    // One stream per point, so that each draw depends on (seed, point index) alone.
    KeyedRandom r(s.seed ^ kNoiseKey, static_cast<std::uint64_t>(index));
    add_motor_noise(x, names, MotorNoise{noise, noise_duration}, r);
  }
  return x;
}

namespace {

void put_evaluation(json& rec, const TaskEvaluation& e) { rec.update(to_json(e)); }

}  // namespace

json run_sweep_point(const SweepSpec& s, const SweepPlan& plan, long index) {
  const auto start = std::chrono::steady_clock::now();
  const Eigen::VectorXd values = plan.point(index);
  json rec = {{"index", index}, {"values", as_vector(values)}};
  const TaskSetup setup = make_task(sweep_point_task(s, plan, values));
  if (s.point == SweepPointKind::evaluate) {
    put_evaluation(rec, setup.task->evaluate(sweep_point_movement(s, plan, *setup.task, values, index)));
  } else {
    TaskOptimizationOptions o;
    o.optimizer = s.optimizer;
    o.polish = s.polish;
    const TaskOptimization r = optimize_task(*setup.task, o);
    put_evaluation(rec, r.best);
    rec["params"] = as_vector(r.result.best_params);
    rec["evaluations"] = r.result.evaluations();
    rec["failed_evaluations"] = r.failed;
    if (!s.polish.algorithm.empty()) {
      rec["polish_evaluations"] = r.result.local_evaluations();
      rec["best_phase"] = r.result.best_phase;
    }
  }
  rec["wall_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return rec;
}

SweepSummary run_sweep(const SweepSpec& spec, const SweepRunOptions& o, SweepEngine& engine) {
  if (o.out_dir.empty()) throw InputError("output folder: expected a folder for the sweep's records");
  if (o.threads < 0) throw InputError(fmt::format("threads {}: expected >= 1 (or 0 for all cores)", o.threads));
  const SweepPlan plan(spec.parameters, spec.sample);
  check_sweep_folder(o.out_dir, spec.canonical, o.resume);  // on every rank, so that all refuse alike
  engine.barrier();
  if (engine.rank() == 0) write_sweep_spec(o.out_dir, spec.canonical);
  engine.barrier();
  const SweepRecords done = read_sweep_records(o.out_dir, plan.size());
  engine.barrier();  // every rank has read the folder before any writes to it
  std::vector<long> todo;
  for (long i = 0; i < plan.size(); ++i)
    if (!done.by_index.count(i)) todo.push_back(i);
  if (o.limit < 0) throw InputError(fmt::format("limit {}: expected an integer >= 0 (0: every point)", o.limit));
  const bool limited = o.limit > 0 && static_cast<long>(todo.size()) > o.limit;
  if (limited) todo.resize(static_cast<std::size_t>(o.limit));
  PointRunOptions run;
  run.todo = std::move(todo);
  run.threads = worker_threads(o.threads, static_cast<long long>(run.todo.size()));
  run.shard_dir = o.out_dir;
  run.attempt = done.last_attempt + 1;
  run.progress = o.progress;
  run_points(run, engine, [&](long index) { return run_sweep_point(spec, plan, index); });
  throw_if_interrupted(fmt::format("the sweep stopped; its records are kept in '{}' (resume it)", o.out_dir));
  engine.barrier();
  if (engine.rank() != 0) return {};
  SweepSummary s = limited ? sweep_records_summary(o.out_dir) : merge_sweep(o.out_dir);
  s.skipped = static_cast<long>(done.by_index.size());
  return s;
}

}  // namespace whip::studies
