#include "apps/studies/task_study.hpp"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <utility>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <nlohmann/json.hpp>

#include "apps/studies/evaluation_log.hpp"
#include "apps/studies/study_json.hpp"
#include "core/checked_number.hpp"
#include "core/error.hpp"
#include "core/io/interrupt.hpp"
#include "core/io/mjcf_contacts.hpp"
#include "core/io/folder_lock.hpp"
#include "core/io/output_file.hpp"
#include "core/io/schema_version.hpp"
#include "core/size_budget.hpp"
#include "core/text.hpp"
#include "optimize/task_settings.hpp"
#include "dynamics/configuration.hpp"
#include "dynamics/kinematics.hpp"
#include "optimize/task_objective.hpp"
#include "optimize/batch_search.hpp"
#include "core/io/parallel.hpp"

namespace whip::studies {
namespace {

// One row of the trajectory per sample, as numbers, and each column's
// precision in the CSV (the time in microseconds, positions and torques to 12
// significant digits, the tip velocity and the joint angles in full).
class TrajectoryRows {
 public:
  enum Digits { fixed6, g12, g17 };
  explicit TrajectoryRows(const WhipTask& task)
      : model_(&task.model()), data_(task.model()), target_(task.options().target) {
    const Model& model = task.model();
    const int arm = model.summary.arm_dof;
    add("t", fixed6);
    const bool ball = model.summary.ball_shoulder;  // theta and phi: the ball's quaternion (w, x, y, z), the elbow
    for (const char* name : {"theta", "phi"}) {
      if (ball)
        for (const char* part : {"w", "x", "y", "z"}) add(fmt::format("{}_{}", name, part), g12);
      for (int j = ball ? 3 : 0; j < arm; ++j) add(fmt::format("{}_{}", name, j + 1), g12);
    }
    for (int j = 0; j < arm; ++j) add(fmt::format("tau_{}", j + 1), g12);
    point("elbow", g12);
    if (model.summary.arm_bodies.size() == 3) point("wrist", g12);
    point("hand", g12);
    for (int k = 0; k < model.summary.whip_nodes; ++k) point(fmt::format("node{}", k + 1), g12);
    point("tip", g12);
    for (const char* name : {"tip_vx", "tip_vy", "tip_vz"}) add(name, g17);
    point("target", g12);
    const std::vector<std::string> names = configuration_names(model);  // quat<n>_w.. for direction nodes
    for (int i = 0; i < model.nq; ++i)
      add(names[i].rfind("quat", 0) == 0 || names[i].rfind("ball", 0) == 0 ? names[i] : fmt::format("q_{}", i + 1), g17);
    row_.resize(columns_.size());
  }
  const std::vector<std::string>& columns() const { return columns_; }
  const std::vector<Digits>& digits() const { return digits_; }
  const std::vector<double>& row(const TaskSample& s) {
    const Model& m = *model_;
    const int arm = m.summary.arm_dof;
    forward_kinematics(m, data_, s.q);
    std::size_t c = 0;
    row_[c++] = s.t;
    const int arm_q = m.joint[static_cast<std::size_t>(arm - 1)].iq + 1;  // 5 with a ball shoulder
    for (int j = 0; j < arm_q; ++j) row_[c++] = s.q[j];
    for (int j = 0; j < arm_q; ++j) row_[c++] = s.phi[j];
    for (int j = 0; j < arm; ++j) row_[c++] = s.tau[j];
    const std::vector<int>& arm_bodies = m.summary.arm_bodies;
    auto put = [&](const Vec3& p) {
      for (int k = 0; k < 3; ++k) row_[c++] = p[k];
    };
    put(data_.world_position[arm_bodies[1]]);  // the elbow joint
    if (arm_bodies.size() == 3) put(data_.world_position[arm_bodies[2]]);  // the wrist joint
    put(body_point(data_, arm_bodies.back(), m.summary.hand_offset));  // the handle
    for (int body : m.summary.node_bodies) put(body_point(data_, body, m.inertia[body].com));
    put(tip_position(m, data_));
    put(tip_velocity(m, data_, s.q, s.qd));  // full precision: the tip-speed objective's check
    put(target_);
    for (int i = 0; i < m.nq; ++i) row_[c++] = s.q[i];
    return row_;
  }

 private:
  void add(std::string name, Digits d) {
    columns_.push_back(std::move(name));
    digits_.push_back(d);
  }
  void point(const std::string& name, Digits d) {
    for (const char* axis : {"_x", "_y", "_z"}) add(name + axis, d);
  }
  const Model* model_;
  Data data_;
  Vec3 target_;
  std::vector<std::string> columns_;
  std::vector<Digits> digits_;
  std::vector<double> row_;
};

// The trajectory CSV of evaluate_task: the provenance line, the header, the rows.
class TrajectoryCsv {
 public:
  TrajectoryCsv(const std::string& path, const WhipTask& task) : out_(path), rows_(task) {
    out_ << csv_provenance_line(make_provenance(task_settings_text(task)));
    out_ << fmt::format("{}\n", fmt::join(rows_.columns(), ","));
  }
  void write(const TaskSample& s) {
    const std::vector<double>& row = rows_.row(s);
    const std::vector<TrajectoryRows::Digits>& digits = rows_.digits();
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c) out_ << ',';
      switch (digits[c]) {
        case TrajectoryRows::fixed6: out_ << fmt::format("{:.6f}", row[c]); break;
        case TrajectoryRows::g12: out_ << fmt::format("{:.12g}", row[c]); break;
        case TrajectoryRows::g17: out_ << fmt::format("{:.17g}", row[c]); break;
      }
    }
    out_ << "\n";
  }
  void commit() { out_.commit(); }

 private:
  OutputFile out_;
  TrajectoryRows rows_;
};

int sample_every(const WhipTask& task, double trajectory_rate) {
  check_positive(trajectory_rate, "trajectory rate");
  checked_samples(task.options().duration, trajectory_rate, "trajectory rows (duration x rate)", max_samples);
  return std::max(1, static_cast<int>(std::lround(1.0 / (trajectory_rate * task.options().integrator.dt))));
}

TaskRun timed_evaluation(const WhipTask& task, const Eigen::VectorXd& params, const TaskSampleFn& sample, int every) {
  const auto start = std::chrono::steady_clock::now();
  TaskRun run;
  run.evaluation = task.evaluate(params, sample, every);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

std::string polish_settings_text(const PolishOptions& p) {
  return p.algorithm.empty() ? std::string()
                             : fmt::format("polish {} evaluations {} starts {} separation {:.17g}\n", p.algorithm,
                                           p.evaluations, p.starts, p.min_separation);
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The log to continue, when resuming one; refuses to overwrite a log unless forced.
std::optional<ResumedLog> resumable_log(const TaskOptimizationOptions& o, const std::string& settings,
                                        const Provenance& provenance) {
  const std::filesystem::path dir = o.out_dir;
  if (!std::filesystem::exists(dir / "evaluations.csv")) return std::nullopt;
  if (o.force) return std::nullopt;
  if (!o.resume)
    throw InputError(fmt::format("output folder '{}' already holds an evaluation log: expected resume (continue it), "
                                 "force (overwrite it) or another folder",
                                 o.out_dir));
  ResumedLog log = read_log_for_resume(o.out_dir);
  if (log.text.empty()) return std::nullopt;  // nothing logged yet: a fresh start
  if (std::filesystem::exists(dir / "settings.txt")) {
    const std::string there = read_text(dir / "settings.txt");
    if (there != settings)
      throw InputError(fmt::format("output folder '{}' holds the log of other settings ({}): expected the same task, "
                                   "model, integrator, algorithm, seed and polish",
                                   o.out_dir, first_line_difference(there, settings)));
  } else if (log.settings_hash != provenance.settings_hash) {
    throw InputError(fmt::format("output folder '{}' holds the log of other settings (hash {}, this run {}): expected "
                                 "the same task, model, integrator, algorithm and seed",
                                 o.out_dir, log.settings_hash, provenance.settings_hash));
  }
  return log;
}

// The start point within the bounds (empty stays empty: the midpoint).
void check_start(const MovementSpace& space, const Eigen::VectorXd& x0) {
  if (x0.size() == 0) return;
  if (x0.size() != space.size())
    throw InputError(fmt::format("start point has {} values: expected {} ({})", x0.size(), space.size(),
                                 fmt::join(space.names, ",")));
  for (Eigen::Index i = 0; i < x0.size(); ++i)
    if (!(x0[i] >= space.lower[i] && x0[i] <= space.upper[i]))  // NaN too
      throw InputError(fmt::format("start point: {} = {} lies outside its bounds [{}, {}]",
                                   space.names[static_cast<std::size_t>(i)], x0[i], space.lower[i], space.upper[i]));
}

// The upper corner is the longest movement the bounds allow (every family's end grows with its durations).
void check_duration(const WhipTask& task) {
  const MovementSpace& space = task.space();
  const double longest = space.end_time(space.upper, task.options().activation_time);
  if (space.family != MovementFamily::single && longest > task.options().duration)
    throw InputError(fmt::format("duration {} s: the {} movement's bounds allow movements that end at {} s: expected "
                                 "a duration >= {}",
                                 task.options().duration, to_string(space.family), longest, longest));
}

// What the optimiser minimises: the task's value, the robust statistic over the draws, or another engine's L*.
// The robust objective's options with the study's threads: the draws of NLopt's
// one point at a time on them, a batch algorithm's on its point's thread.
RobustOptions study_robust(const TaskOptimizationOptions& o) {
  RobustOptions r = *o.robust;
  r.threads = is_batch_algorithm(o.optimizer.algorithm) ? 1 : o.threads;
  return r;
}

Objective study_objective(const WhipTask& task, const TaskOptimizationOptions& o) {
  if (o.robust) return robust_objective(task, study_robust(o));
  if (!o.engine) return task_objective(task);
  const auto evaluate = o.engine->evaluate;
  return [evaluate](const Eigen::VectorXd& x, bool& ok) {
    const TaskEvaluation e = evaluate(x);
    ok = e.ok;
    return e.ok ? e.L_star : failed_evaluation_penalty;
  };
}

}  // namespace

ModelConfig preset_task_model(const std::string& name, TaskKind kind) {
  ModelConfig c = preset(name);
  c.description = fmt::format("preset '{}': {}", name, c.description);
  c.arm = kind == TaskKind::planar ? ArmKind::planar : ArmKind::spatial;
  if (kind == TaskKind::spatial && !c.whip.spatial) {
    c.whip.spatial = true;
    if (c.whip.node_radius == 0.0) c.whip.node_radius = default_spatial_node_radius;
  }
  c.whip.validate();
  return c;
}

ModelConfig fitted_task_model(TaskKind kind) { return preset_task_model("fitted", kind); }

TaskSetup make_task(const TaskSetupOptions& o) {
  TaskSetup r;
  r.model_description = o.model.description;
  r.model = std::make_unique<Model>(o.model.build());
  check_positive(o.duration, "duration");
  check_non_negative(o.activation_time, "activation time");
  if (!(o.activation_time < o.duration))
    throw InputError(fmt::format("activation time {} with the duration {}: expected t0 < T (the movement starts "
                                 "within the run)",
                                 o.activation_time, o.duration));
  // The target index only matters for the default target (as before: an explicit target ignores it).
  const bool given_target = o.target || o.model.target;
  TaskOptions to = make_task_options(*r.model, o.kind, given_target ? 1 : o.target_index);
  to.duration = o.duration;
  to.activation_time = o.activation_time;
  to.integrator = o.integrator;
  to.movement = o.movement;
  to.objective = o.objective;
  to.track_tip_speed = o.track_tip_speed;
  to.accuracy = o.accuracy;
  if (o.stiffness_matrix == StiffnessMatrix::symmetric) to.gains = symmetric_gains(to.gains);
  for (const auto& [what, scale] : {std::pair<const char*, double>{"gains scale", o.gains_scale},
                                    {"stiffness scale", o.stiffness_scale},
                                    {"damping scale", o.damping_scale}})
    check_positive(scale, what);
  to.gains.K *= o.gains_scale * o.stiffness_scale;  // make_task_options gave the kind's gains
  to.gains.B *= o.gains_scale * o.damping_scale;
  if (o.target)
    to.target = *o.target;
  else if (o.model.target)  // a model file's target (MJCF)
    to.target = *o.model.target;
  constexpr double max_target_distance = 1e3;  // [m]; the arm and whip reach about 2.4 m
  if (!to.target.allFinite() || to.target.cwiseAbs().maxCoeff() > max_target_distance)
    throw InputError(fmt::format("target {:g},{:g},{:g}: expected finite coordinates within {:g} m of the shoulder",
                                 to.target.x(), to.target.y(), to.target.z(), max_target_distance));
  if (o.contacts) to.contacts = task_contact_model(*r.model, o.model_file, to.target);
  r.task = std::make_unique<WhipTask>(*r.model, o.kind, to);
  return r;
}

TaskSetup make_preset_task(TaskSetupOptions base, TaskKind kind, const std::string& preset, int target_index) {
  base.kind = kind;
  base.model = preset_task_model(preset, kind);
  base.target.reset();
  base.target_index = target_index;
  return make_task(base);
}

TaskRun evaluate_task(const WhipTask& task, const Eigen::VectorXd& params, const std::string& trajectory_csv,
                      double trajectory_rate) {
  if (trajectory_csv.empty()) return timed_evaluation(task, params, {}, 1);
  const int every = sample_every(task, trajectory_rate);
  TrajectoryCsv csv(trajectory_csv, task);
  const TaskRun run = timed_evaluation(task, params, [&csv](const TaskSample& s) { csv.write(s); }, every);
  if (run.evaluation.ok) csv.commit();
  return run;
}

TaskRun evaluate_task(const WhipTask& task, const Eigen::VectorXd& params, TaskTrajectory& trajectory,
                      double trajectory_rate) {
  const int every = sample_every(task, trajectory_rate);
  TrajectoryRows rows(task);
  trajectory.columns = rows.columns();
  trajectory.values.clear();
  trajectory.rows = 0;
  const TaskRun run = timed_evaluation(task, params, [&](const TaskSample& s) {
    const std::vector<double>& row = rows.row(s);
    trajectory.values.insert(trajectory.values.end(), row.begin(), row.end());
    ++trajectory.rows;
  }, every);
  return run;
}

int optimization_threads(const TaskOptimizationOptions& o, int parameter_count) {
  if (!is_batch_algorithm(o.optimizer.algorithm)) {
    if (o.robust) {  // the draws run on the threads (study_robust)
      if (o.threads < 0) throw InputError(fmt::format("threads {}: expected >= 0 (0: all cores)", o.threads));
      return worker_threads(o.threads, o.robust->draws);
    }
    if (o.threads != 1)
      throw InputError(fmt::format("threads {} with algorithm '{}': expected 1 (it evaluates one point at a time; the "
                                   "batch algorithms {} evaluate a population on several)",
                                   o.threads, o.optimizer.algorithm, fmt::join(batch_algorithms(), ", ")));
    return 1;
  }
  if (o.threads < 0) throw InputError(fmt::format("threads {}: expected >= 0 (0: all cores)", o.threads));
  const int population = o.optimizer.population > 0 ? o.optimizer.population
                                                     : default_population(o.optimizer.algorithm, parameter_count);
  return worker_threads(o.threads, population);
}

int TaskOptimizationOptions::budget() const {
  return optimizer.max_evaluations + (polish.algorithm.empty() ? 0 : polish.evaluations);
}

TaskOptimization optimize_task(const WhipTask& task, const TaskOptimizationOptions& o,
                               const std::function<void(int, double)>& progress) {
  o.optimizer.validate();
  if (!o.polish.algorithm.empty() && o.polish.evaluations == 0)
    throw InputError("polish: expected a local evaluation budget as well");
  o.polish.validate();
  const MovementSpace& space = task.space();
  check_duration(task);
  check_start(space, o.x0);
  TaskOptimization r;
  if (o.robust && o.engine)
    throw InputError("a robust objective with another engine: expected at most one of them");
  if (o.robust) o.robust->validate();
  const std::string optimization = optimization_settings_text(task, o.optimizer) +  // the model's MJCF export inside
                                   (o.robust ? robust_settings_text(*o.robust) : std::string()) +
                                   (o.engine ? o.engine->settings : std::string());
  r.provenance = make_provenance(optimization);
  const std::string settings = optimization + polish_settings_text(o.polish);
  std::optional<FolderLock> lock;
  std::optional<EvaluationLogWriter> log;
  EvaluationLog replay;
  if (!o.out_dir.empty()) {
    create_output_folder(o.out_dir);
    lock.emplace(o.out_dir);
    const std::optional<ResumedLog> resumed = resumable_log(o, settings, r.provenance);
    if (resumed) {
      replay = resumed->records;
      log.emplace(o.out_dir, resumed->text);
    } else {
      write_file(std::filesystem::path(o.out_dir) / "settings.txt", settings);
      log.emplace(o.out_dir, space.names, r.provenance);
    }
  }
  const Objective simulate = study_objective(task, o);
  const InterruptPolling polling;  // SIGINT / SIGTERM: stop before the next evaluation (batch)
  int calls = 0;
  // The k-th point asked for (0-based) from the log, which must hold it; false when past its end.
  const auto from_log = [&](std::size_t k, const Eigen::VectorXd& x, BatchValue& v) {
    if (k >= replay.size()) return false;
    if (replay.params[k].size() != x.size() || (replay.params[k].array() != x.array()).any())
      throw InputError(fmt::format("resumed evaluation {}: the optimiser asks for other parameters than the log's: "
                                   "expected the run that wrote it (same settings, same whip build)",
                                   k + 1));
    ++r.replayed;
    v.ok = replay.ok[k];
    v.value = replay.values[k];
    return true;
  };
  const Objective objective = [&](const Eigen::VectorXd& x, bool& ok) {
    throw_if_interrupted("the optimisation stopped");
    BatchValue v;
    if (!from_log(static_cast<std::size_t>(calls++), x, v)) {
      ++r.simulated;
      v.value = simulate(x, v.ok);
    }
    ok = v.ok;
    return v.value;
  };
  const int threads = optimization_threads(o, space.size());
  const BatchObjective simulate_batch = parallel_batch(simulate, threads);
  const BatchObjective batch = [&](const std::vector<Eigen::VectorXd>& points) {  // the log's first, the rest in parallel
    throw_if_interrupted("the optimisation stopped");
    std::vector<BatchValue> out(points.size());
    std::vector<Eigen::VectorXd> fresh;
    std::vector<std::size_t> slots;
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!from_log(static_cast<std::size_t>(calls++), points[i], out[i])) {
        fresh.push_back(points[i]);
        slots.push_back(i);
      }
    const std::vector<BatchValue> simulated = simulate_batch(fresh);
    for (std::size_t j = 0; j < slots.size(); ++j) out[slots[j]] = simulated[j];
    r.simulated += static_cast<int>(fresh.size());
    return out;
  };
  double best = failed_evaluation_penalty;
  Eigen::VectorXd best_params = o.x0;
  int logged = 0;
  const EvaluationCallback on_evaluation = [&](const EvaluationRecord& rec) {
    if (!rec.ok) ++r.failed;
    if (rec.value < best || logged == 0) best_params = rec.params;
    best = std::min(best, rec.value);
    logged = rec.index;
    if (log && static_cast<std::size_t>(rec.index) > replay.size()) log->append(rec);
    if (progress) progress(rec.index, best);
  };
  try {
    r.threads = threads;
    r.result = minimize_and_polish(objective, space.lower, space.upper, o.x0, o.optimizer, o.polish, on_evaluation,
                                   batch);
  } catch (const Interrupted& e) {  // the log is flushed line by line; best.json marked partial
    if (!log) throw;
    log->commit();
    write_file(std::filesystem::path(o.out_dir) / "best.json",
               with_schema_version(partial_optimum_json(best_params, best, logged, task, r.provenance,
                                                        o.robust.has_value()))
                       .dump(2) +
                   "\n");
    throw Interrupted(fmt::format("{}: {} evaluations kept in '{}' (resume with the same command and its resume "
                                  "option), best.json partial",
                                  e.what(), logged, o.out_dir),
                      e.signal());
  }
  r.best = o.engine ? o.engine->evaluate(r.result.best_params) : task.evaluate(r.result.best_params);
  if (o.robust) r.robust = evaluate_robust(task, r.result.best_params, study_robust(o));
  if (log) {
    log->commit();
    write_file(std::filesystem::path(o.out_dir) / "best.json",
               with_schema_version(optimum_json(r, task, o.robust.has_value())).dump(2) + "\n");
  }
  return r;
}

}  // namespace whip::studies
