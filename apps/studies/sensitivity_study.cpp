#include "apps/studies/sensitivity_study.hpp"

#include <chrono>
#include <cmath>
#include <mutex>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/io/interrupt.hpp"
#include "core/io/output_file.hpp"
#include "core/io/provenance.hpp"
#include "core/io/parallel.hpp"
#include "optimize/task_settings.hpp"

namespace whip::studies {
namespace {

void check(const WhipTask& task, const SensitivityOptions& o) {
  if (!task.options().measures_hit())
    throw InputError("the sensitivity study counts hits: expected a task with the hit objective");
  if (!(o.step > 0.0 && o.step <= 1.0))
    throw InputError(fmt::format("sensitivity step {}: expected an offset 0 < x <= 1 (rad or s)", o.step));
  if (o.threads < 0) throw InputError(fmt::format("threads {}: expected >= 0 (0: all cores)", o.threads));
  if (o.max_steps < 1) throw InputError(fmt::format("sensitivity max steps {}: expected at least 1", o.max_steps));
  for (int i : o.parameters)
    if (i < 0 || i >= task.parameter_count())
      throw InputError(fmt::format("sensitivity parameter index {}: expected 0 to {}", i, task.parameter_count() - 1));
}

// One direction (sign +-1) of parameter `index`, from step 1 until a miss or the cap.
SensitivitySearch search(const WhipTask& task, const Eigen::VectorXd& base, int index, int sign,
                         const SensitivityOptions& o, const std::function<void()>& counted) {
  SensitivitySearch s;
  s.stop = "cap";
  Eigen::VectorXd x = base;
  for (int k = 1; k <= o.max_steps; ++k) {
    throw_if_interrupted("the sensitivity study stopped");
    x[index] = base[index] + sign * k * o.step;  // k * step, not a running sum
    TaskEvaluation e;
    try {
      e = task.evaluate(x);
    } catch (const InputError&) {  // outside the parameter's domain (D <= 0)
      s.stop = "invalid";
      s.first_miss = k;
      return s;
    }
    ++s.evaluations;
    counted();
    if (e.ok && e.hit) {
      s.last_hit = k;
      continue;
    }
    s.stop = e.ok ? "miss" : "failed";
    s.first_miss = k;
    s.miss_distance = e.ok ? e.hit_distance : failed_evaluation_penalty;
    return s;
  }
  return s;
}

}  // namespace

void check_sensitivity(const WhipTask& task, const Eigen::VectorXd& params, const SensitivityOptions& o) {
  check(task, o);
  task.check_parameters(params);
}

SensitivityResult run_sensitivity(const WhipTask& task, const Eigen::VectorXd& params, const SensitivityOptions& o) {
  check_sensitivity(task, params, o);
  const auto start = std::chrono::steady_clock::now();
  const InterruptPolling polling;
  SensitivityResult r;
  r.step = o.step;
  r.max_steps = o.max_steps;
  std::mutex lock;
  int done = 0;
  const std::function<void()> counted = [&] {
    const std::lock_guard<std::mutex> guard(lock);
    ++done;
    if (o.progress) o.progress(done);
  };
  r.base = task.evaluate(params);
  counted();
  std::vector<int> indices = o.parameters;
  if (indices.empty())
    for (int i = 0; i < task.parameter_count(); ++i) indices.push_back(i);
  for (int i : indices)
    r.rows.push_back({task.parameter_names()[static_cast<std::size_t>(i)], i, params[i], {}, {}});
  const bool base_hits = r.base.ok && r.base.hit;
  r.threads = o.threads > 0 ? o.threads : hardware_threads();
  if (base_hits) {
    parallel_for(static_cast<int>(2 * r.rows.size()), r.threads, [&](int job) {
      SensitivityRow& row = r.rows[static_cast<std::size_t>(job / 2)];
      const int sign = job % 2 == 0 ? -1 : 1;
      (sign < 0 ? row.down : row.up) = search(task, params, row.index, sign, o, counted);
    });
  } else {
    for (SensitivityRow& row : r.rows) row.down.stop = row.up.stop = "base";
  }
  r.evaluations = done;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

void write_sensitivity_csv(const std::string& path, const WhipTask& task, const SensitivityResult& r) {
  OutputFile out(path);
  out << csv_provenance_line(make_provenance(task_settings_text(task) + fmt::format("sensitivity step {:.17g}\n", r.step)));
  out << "parameter,base,lower,upper,lower_offset,upper_offset,lower_miss,upper_miss,lower_stop,upper_stop,"
         "lower_miss_distance,upper_miss_distance,evaluations\n";
  const auto miss = [&](const SensitivitySearch& s, double base, int sign) {
    return s.first_miss > 0 ? fmt::format("{:.17g}", base + sign * s.first_miss * r.step) : std::string();
  };
  for (const SensitivityRow& row : r.rows)
    out << fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{},{},{},{:.9g},{:.9g},{}\n", row.name, row.base,
                       r.lower(row), r.upper(row), -row.down.last_hit * r.step, row.up.last_hit * r.step,
                       miss(row.down, row.base, -1), miss(row.up, row.base, 1), row.down.stop, row.up.stop,
                       row.down.miss_distance, row.up.miss_distance, row.down.evaluations + row.up.evaluations);
  out.commit();
}

}  // namespace whip::studies
